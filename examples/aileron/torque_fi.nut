// torque_fi.nut -- the transient response of the aileron torque with the
// position angle given as a signal (the paper's Table 1, row 5, input fi).
// On the same classes as aileron.nut.  The aileron's equations
//   der(fi) = om,  I*der(om) = Ta - Tf - T
// then need om = der(fi) (derivative of a given signal) AND der(om), the
// second derivative of the signal: the planner must differentiate the
// relation der(fi) = om once more (index reduction).  Kept apart so that
// aileron.nut checks while the compiler cannot do that yet.
use "aileron.nut";

/// The same with the angle given, fi(t) = 1.6 mrad * sin(2 pi 2 t): needs
/// om = der(fi) and der(om), the second derivative of the given signal.
task torque_fi on Ehpcs {
  given fi = sine(1.5915e-3, 2, 0, 0), Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt;
  transient(t1 = 0.5, dt = 1e-5, method = rk4);
  output "torque_fi.csv";
  plot T, Iin, Qp, Qt;
}
