// error: tests/bad/unit_modification.nut:3:20: error: 'A' is in m2 (m²), the value given it mm (m)
class B { param A = 1e-6 [m2]; var y [m2]; rel y = A; }
class C { var b: B(A = 2 [mm]); }
