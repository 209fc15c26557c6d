// Friction and backlash of the knowledge base against their laws.
use "hydraulics.nut";

/// Stribeck friction between two ports (Fc 100 N, Fbrk 130 N, vbrk 0.01 m/s,
/// viscous 50 N*s/m): force against the relative velocity.
task stribeck on Friction(f = 50) { given v2 = 0, v1 = sweep(-0.05, 0.05, 21); find F1; static; }
/// ... at the breakaway velocity: the peak, Fbrk (to within Fc*(1 - tanh 10)).
task breakaway on Friction { given v2 = 0.2, v1 = 0.21; find F1; static; }
/// The rotational one: torque against angular velocity.
task rot_stribeck on RotFriction(Tc = 10, Tbrk = 15, ombrk = 0.1, f = 2) { given om2 = 0, om1 = sweep(-1, 1, 21); find T1; static; }
/// Seal friction: Coulomb level rising with the sealed pressures (a negative pressure seals nothing).
task seal on SealFriction { given pa = 15e6, pb = -0.5e5, v = sweep(-0.02, 0.02, 9); find Fc, F; static; }

/// Backlash with elastic contact (play 0.1 mm, 1e7 N/m, 1e4 N*s/m) and its
/// smoothing made small: no force inside +-b/2, the contact law outside.
task backlash on Backlash(d = 1e4, law.cgap = 0, law.eps = 1e-7) { given v2 = 0, dx = sweep(-1.5e-4, 1.5e-4, 31); find F1; static; }
/// The default smoothing (eps = b/10, weak stiffness 1e-2*c inside the play), on its own law.
task backlash_smooth on Backlash { given v2 = 0, dx = sweep(-1.5e-4, 1.5e-4, 31); find F1; static; }
/// The inverse: the deflection under a force, in contact (Newton on the
/// regularised law; without the weak stiffness inside the play its slope
/// there would be zero).
task backlash_inverse on Backlash { given v2 = 0, F1 = -300; find dx; static; }

/// The law with a velocity: contact damping, which never pulls.
class BacklashLawProbe {
  var bl: BacklashLaw(b = 1e-4, c = 1e7, d = 1e4, cgap = 0, eps = 1e-7);
  var x "deflection [m]", v "deflection rate [m/s]", F "force [N]";
  rel F = bl.F(x, v);
}
task contact_damping on BacklashLawProbe { given x = 0.08e-3, v = sweep(-0.05, 0.05, 11); find F; static; }
/// Torsion with backlash: torque against twist (play 1e-3 rad, 1e6 N*m/rad).
task rot_backlash on RotBacklash(b = 1e-3, law.cgap = 0, law.eps = 1e-6) { given om2 = 0, fibl = sweep(-2e-3, 2e-3, 21); find T1; static; }
