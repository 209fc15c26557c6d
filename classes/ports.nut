// ports.nut -- port base classes of the nutc knowledge base.
//
// Convention (Grossschmidt's multi-port notation, the aileron paper sec. 3):
// left ports odd, right ports even; A = potential variable (pressure, force,
// torque, voltage), B = flow variable (volumetric flow, velocity, angular
// velocity, current).  A port is an alias, potential first.  B1 ENTERS the
// element at its left port, B2 LEAVES it at its right port, so a chain of
// four-ports connected right-to-left carries one flow through.
//
// "Two-port" = one port (one A, B pair); "four-port" = two ports (left, right).

/// Constants every element may use.
class Element {
  param pi = 3.141592653589793 [-] "pi [-]; the constant";
  param g = 9.80665 [m/s2] "standard gravity [m/s2]; ISO 80000-3";
}

/// Hydraulic two-port: one port, pressure p1 and flow Q1 entering.
class HydTwoPort super Element {
  var p1 [Pa] "pressure at the port [Pa], gauge", Q1 [m3/s] "volumetric flow entering the port [m3/s]";
  alias left = (p1, Q1) "hydraulic port (A1 = p1, B1 = Q1)";
}

/// Hydraulic four-port: Q1 enters at the left port, Q2 leaves at the right port.
class HydFourPort super Element {
  var p1 [Pa] "left pressure [Pa], gauge", Q1 [m3/s] "flow entering at the left [m3/s]";
  var p2 [Pa] "right pressure [Pa], gauge", Q2 [m3/s] "flow leaving at the right [m3/s]";
  alias left = (p1, Q1) "left port (A1 = p1, B1 = Q1)";
  alias right = (p2, Q2) "right port (A2 = p2, B2 = Q2)";
}

/// Translational two-port: force F1 and velocity v1.
class TransTwoPort super Element {
  var F1 [N] "force at the port [N]", v1 [m/s] "velocity at the port [m/s]";
  alias left = (F1, v1) "mechanical port (A1 = F1, B1 = v1)";
}

/// Translational four-port: v1 enters at the left, v2 leaves at the right;
/// F1 acts on the element at the left port, F2 is the force it passes on.
class TransFourPort super Element {
  var F1 [N] "left force [N]", v1 [m/s] "left velocity [m/s]";
  var F2 [N] "right force [N]", v2 [m/s] "right velocity [m/s]";
  alias left = (F1, v1) "left port (A1 = F1, B1 = v1)";
  alias right = (F2, v2) "right port (A2 = F2, B2 = v2)";
}

/// Rotational two-port: torque T1 and angular velocity om1.
class RotTwoPort super Element {
  var T1 [N*m] "torque at the port [N*m]", om1 [rad/s] "angular velocity at the port [rad/s]";
  alias left = (T1, om1) "rotational port (A1 = T1, B1 = om1)";
}

/// Rotational four-port.
class RotFourPort super Element {
  var T1 [N*m] "left torque [N*m]", om1 [rad/s] "left angular velocity [rad/s]";
  var T2 [N*m] "right torque [N*m]", om2 [rad/s] "right angular velocity [rad/s]";
  alias left = (T1, om1) "left port (A1 = T1, B1 = om1)";
  alias right = (T2, om2) "right port (A2 = T2, B2 = om2)";
}

/// Electrical two-port: voltage U1 and current I1 entering.
class ElecTwoPort super Element {
  var U1 [V] "voltage at the port [V]", I1 [A] "current entering the port [A]";
  alias left = (U1, I1) "electrical port (A1 = U1, B1 = I1)";
}

/// Electrical four-port.
class ElecFourPort super Element {
  var U1 [V] "left voltage [V]", I1 [A] "current entering at the left [A]";
  var U2 [V] "right voltage [V]", I2 [A] "current leaving at the right [A]";
  alias left = (U1, I1) "left port (A1 = U1, B1 = I1)";
  alias right = (U2, I2) "right port (A2 = U2, B2 = I2)";
}
