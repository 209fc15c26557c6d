// circuits.nut -- electrical circuit elements: resistor, capacitor,
// inductor, sources, ground, a node, a smooth diode and a DC motor.
// Ports (U, I) as ports.nut: U is the potential [V], I the current [A]
// entering at a left port and leaving at a right one; a two-terminal element
// is a four-port (its two terminals), a chain source -> R -> C -> ground
// carries one current through.  Node potentials are against the ground.
use "ports.nut";
use "smooth.nut";

/// Resistor: U1 - U2 = R*I.
class Resistor super ElecFourPort {
  param R = 1e3 "resistance [Ohm]; generic placeholder";
  var I "current [A]";
  rel U1 - U2 = R*I;
  rel I1 = I;
  rel I2 = I;
}

/// Capacitor: C*der(uc) = I, uc = U1 - U2 (the voltage state).
class Capacitor super ElecFourPort {
  param C = 1e-6 "capacitance [F]; generic placeholder";
  param u0 = 0 "start voltage [V]; start value";
  var uc = u0 "voltage across [V]", I "current [A]";
  rel C*der(uc) = I;
  rel U1 - U2 = uc;
  rel I1 = I;
  rel I2 = I;
}

/// Inductor: L*der(I) = U1 - U2 (the current state).
class Inductor super ElecFourPort {
  param L = 1e-3 "inductance [H]; generic placeholder";
  param I0 = 0 "start current [A]; start value";
  var I = I0 "current [A]";
  rel L*der(I) = U1 - U2;
  rel I1 = I;
  rel I2 = I;
}

/// Electrical source base: one right port (U2, I2 leaving).
class ElecSourcePort super Element {
  var U2 "potential at the port [V]", I2 "current leaving at the port [A]";
  alias right = (U2, I2) "electrical port (A2 = U2, B2 = I2)";
}

/// Ideal voltage source against the ground: U2 = U0 (a task may give U2
/// as a signal instead).
class VoltageSource super ElecSourcePort {
  param U0 = 24 "voltage [V]; generic placeholder";
  rel U2 = U0;
}

/// Ideal current source: I2 = I0.
class CurrentSource super ElecSourcePort {
  param I0 = 1 "current [A]; generic placeholder";
  rel I2 = I0;
}

/// Ground: the end of a chain, potential 0, taking the current that enters.
class Ground super ElecTwoPort {
  rel U1 = 0;
}

/// Node where three branches meet: one potential, I1 = I2 + I3.
class ElecNode super ElecFourPort {
  var U3 "branch potential [V]", I3 "current leaving at the branch [A]";
  alias branch = (U3, I3) "branch port";
  rel U2 = U1;
  rel U3 = U1;
  rel I1 = I2 + I3;
}

/// Diode, smooth: an ideal diode with a forward voltage Uf, on-resistance
/// Ron and off-conductance Goff, the knee rounded over eU (softplus: its
/// tail in reverse is eU*exp(-|U - Uf|/eU)/Ron, nothing next to Goff):
///   I = softplus(U - Uf, eU)/Ron + Goff*U,   U = U1 - U2.
class Diode super ElecFourPort, Smooth {
  param Uf = 0.7 "forward voltage [V]; silicon";
  param Ron = 0.05 "on-resistance [Ohm]; assumption (a 1 A rectifier)";
  param Goff = 1e-9 "off-conductance [S]; regularisation";
  param eU = 0.02 "knee smoothing [V]; regularisation";
  var I "current, anode to cathode [A]";
  rel I = softplus(U1 - U2 - Uf, eU)/Ron + Goff*(U1 - U2);
  rel I1 = I;
  rel I2 = I;
}

/// Permanent-magnet DC motor: armature (Ra, La) between the terminals
/// (left: +, right: -), torque and back-emf constant k, rotor inertia J,
/// viscous friction b; the shaft port gives the load the torque T:
///   La*der(I) = U1 - U2 - Ra*I - k*om,   J*der(om) = k*I - b*om - T.
/// Steady state at voltage U and load T: om = (k*U - Ra*T)/(k^2 + Ra*b)
/// (a static task: der(I) = der(om) = 0).  The shaft angle is the load's
/// (an Inertia with an angle, or an Integrator of om).
class DCMotor super ElecFourPort {
  param Ra = 1 "armature resistance [Ohm]; generic placeholder (a 24 V, 100 W class motor)";
  param La = 1e-3 "armature inductance [H]; generic placeholder";
  param k = 0.05 "torque and back-emf constant [N*m/A] (= V*s/rad); generic placeholder";
  param J = 1e-4 "rotor inertia [kg*m2]; generic placeholder";
  param b = 1e-5 "viscous friction [N*m*s/rad]; generic placeholder";
  var I = 0 "armature current [A]", om = 0 "shaft angular velocity [rad/s]", T "torque delivered to the load [N*m]";
  alias shaft = (T, om) "shaft port: torque delivered to the load, angular velocity";
  rel La*der(I) = U1 - U2 - Ra*I - k*om;
  rel J*der(om) = k*I - b*om - T;
  rel I1 = I;
  rel I2 = I;
}
