// drives.nut -- mechanical transmission elements and loads for circuits:
// a mass with end stops, a load with gravity, lever, gear, rack and pinion.
// Translational ports (F, v), rotational ports (T, om), as ports.nut: the
// flow variable (v, om) enters at a left port and leaves at a right one,
// F1/T1 acts on the element at its left port, F2/T2 is what it passes on.
// The converters are ideal (massless, lossless): power in = power out.
use "ports.nut";
use "smooth.nut";

/// Mass between two ports with end stops at xmin and xmax (stiff smooth
/// springs kst with contact damping dst, as the cylinders' stops):
///   m*der(v) = F1 - F2 - Fst,  der(x) = v,
///   Fst = kst*(sp(x - xmax, ex) - sp(xmin - x, ex)) + dst*v*(sstep(x - xmax, ex) + sstep(xmin - x, ex)).
class MassStops super TransFourPort, Smooth {
  param m = 1 "mass [kg]; generic placeholder, set per instance";
  param xmin = 0 "lower end stop [m]; generic placeholder";
  param xmax = 0.1 "upper end stop [m]; generic placeholder";
  param kst = 1e8 "stop stiffness [N/m]; assumption";
  param dst = 1e4 "stop damping in contact [N*s/m]; assumption";
  param ex = 1e-6 "smoothing of the contact [m]; regularisation";
  param x0 = 0 "start position [m]; start value";
  var x = x0 "position [m]", v = 0 "velocity [m/s]", Fst "stop force [N]";
  rel der(x) = v;
  rel Fst = kst*(sp(x - xmax, ex) - sp(xmin - x, ex)) + dst*v*(sstep(x - xmax, ex) + sstep(xmin - x, ex));
  rel m*der(v) = F1 - F2 - Fst;
  rel v1 = v;
  rel v2 = v;
}

/// Load with gravity at the end of a chain: a mass m moved along a path
/// inclined at theta to the horizontal (pi/2: lifted vertically), with
/// viscous friction b:  m*der(v) = F1 - m*g*sin(theta) - b*v,  v1 = v.
/// Its position is the actuator's (a cylinder's x): a second position
/// state here would make a static task over-determined (v = 0 twice).
class GravityLoad super TransTwoPort {
  param m = 100 "mass [kg]; generic placeholder, set per instance";
  param theta = pi/2 "inclination of the path [rad]; pi/2: vertical lift";
  param b = 0 "viscous friction [N*s/m]; 0: none unless set";
  var v = 0 "velocity, up the path [m/s]";
  rel m*der(v) = F1 - m*g*sin(theta) - b*v;
  rel v1 = v;
}

/// Lever (massless, rigid): arms a1 (left port) and a2 (right port) about
/// the pivot; v2 = (a2/a1)*v1 and F1*v1 = F2*v2, so F1 = (a2/a1)*F2.
class Lever super TransFourPort {
  param a1 = 0.1 "arm at the left port [m]; generic placeholder";
  param a2 = 0.2 "arm at the right port [m]; generic placeholder";
  rel v2 = a2/a1*v1;
  rel F1 = a2/a1*F2;
}

/// Ideal gear: ratio i = om1/om2 (i > 1: a reduction), T2 = i*T1.
class Gear super RotFourPort {
  param i = 10 "ratio om1/om2 [-]; generic placeholder";
  rel om1 = i*om2;
  rel T2 = i*T1;
}

/// Rack and pinion (or any rotational-translational converter, a ball
/// screw with r = lead/(2*pi)): pinion radius r, v = r*om, T = r*F.
/// Left port rotational (T1, om1), right port translational (F2, v2).
class RackPinion super Element {
  param r = 0.02 "pinion pitch radius [m]; generic placeholder";
  var T1 "torque into the pinion [N*m]", om1 "pinion angular velocity [rad/s]";
  var F2 "force on the rack's load [N]", v2 "rack velocity [m/s]";
  alias left = (T1, om1) "rotational port (pinion)";
  alias right = (F2, v2) "translational port (rack)";
  rel v2 = r*om1;
  rel T1 = r*F2;
}
