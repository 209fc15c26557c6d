// Constraints between states that nutc differentiates itself (index
// reduction): bodies joined rigidly, on a lever, on a gear pair.
class Body {
  param m = 1 "mass [kg]";
  var x = 0 "position [m]", v = 0 "velocity [m/s]", F "force on it [N]";
  rel der(x) = v;
  rel m*der(v) = F;
}

/// Two masses joined by a rigid link of length L, pushed by F at a:
/// acceleration F/(m1 + m2), link force m2*a.
class Rigid {
  param F = 6 "push [N]", L = 0.5 "link length [m]";
  var a: Body(m = 1), b: Body(m = 2, x = 0.5), f "link force [N]";
  rel a.F = F - f;
  rel b.F = f;
  rel b.x = a.x + L;
}
task push on Rigid { find a.x, b.x, a.v, b.v, f; transient(t1 = 2, dt = 0.5); }

/// The same link with b's start value left to the constraint.
class RigidFree {
  param F = 6 "push [N]", L = 0.5 "link length [m]";
  var a: Body(m = 1), b: Body(m = 2), f "link force [N]";
  rel a.F = F - f;
  rel b.F = f;
  rel b.x = a.x + L;
}

/// Joined at one point: the positions are one variable, the velocities tied.
class Joined {
  param F = 6 "push [N]";
  var a: Body(m = 1), b: Body(m = 2), f "link force [N]";
  rel a.F = F - f;
  rel b.F = f;
  rel b.x = a.x;
}
task joined on Joined { find a.x, b.x, a.v, b.v, f; transient(t1 = 2, dt = 0.5, method = dopri5); }

/// An ideal lever: b moves r times as far as a, the other way; the force
/// on b's side is f, on a's r*f (power balance).  Reduced mass at a:
/// m1 + r^2*m2.
class Lever {
  param F = 10 "push at a [N]", r = 3 "lever ratio [-]";
  var a: Body(m = 2), b: Body(m = 0.5), f "force on b from the lever [N]";
  rel a.F = F - r*f;
  rel b.F = -f;
  rel b.x = -r*a.x;
}
task lever on Lever { find a.x, a.v, b.x, b.v, f; transient(t1 = 1, dt = 0.25, method = cvode, rtol = 1e-10, atol = 1e-12); }

/// A gear pair of ratio n on angles (index 3): gear 2 turns n times as
/// fast and takes Tg/n; reduced inertia J1 + n^2*J2.
class Gear {
  param J1 = 1 "[kg*m2]", J2 = 2 "[kg*m2]", n = 2 "ratio [-]", T = 1 "drive torque [N*m]";
  var phi1 = 0 "[rad]", phi2 = 0 "[rad]", w1 = 0 "[rad/s]", w2 = 0 "[rad/s]", Tg "tooth torque on gear 1 [N*m]";
  rel der(phi1) = w1;
  rel der(phi2) = w2;
  rel J1*der(w1) = T - Tg;
  rel J2*der(w2) = Tg/n;
  rel phi2 = n*phi1;
}
task gear on Gear { find phi1, phi2, w1, w2, Tg; transient(t1 = 2, dt = 0.5); }

/// A body without start values: index reduction computes them.
class Slider {
  param m = 1 "mass [kg]";
  var x "position [m]", v "velocity [m/s]", F "force on it [N]";
  rel der(x) = v;
  rel m*der(v) = F;
}

/// b has no start values: it is the dependent one, its start from the link.
class LinkFree {
  param F = 6 "push [N]", L = 0.5 "link length [m]";
  var a: Body(m = 1, x = 0.25), b: Slider(m = 2), f "link force [N]";
  rel a.F = F - f;
  rel b.F = f;
  rel b.x = a.x + L;
}
task free_b on LinkFree { find a.x, b.x, b.v, f; transient(t1 = 1, dt = 0.5); }

/// a has none, declared first: still the dependent one.
class LinkFreeA {
  param F = 6 "push [N]", L = 0.5 "link length [m]";
  var a: Slider(m = 1), b: Body(m = 2, x = 1), f "link force [N]";
  rel a.F = F - f;
  rel b.F = f;
  rel b.x = a.x + L;
}
task free_a on LinkFreeA { find a.x, b.x, a.v, f; transient(t1 = 1, dt = 0.5); }

/// A start value that contradicts the link.
task wrong_start on Rigid(b.x = 0.4) { find a.x, b.x; transient(t1 = 1, dt = 0.5); }
