// smooth.nut -- smooth (C-infinity) stand-ins for the kinks of fluid power:
// a valve that opens at a pressure, a spool edge that opens at an overlap,
// an end stop that touches.  Written with square roots, so that Newton and
// every integrator see a finite, continuous slope everywhere (a kink such as
// max(x, 0) stalls Newton at the corner and costs an explicit integrator its
// order).  Each has a width e: the corner is rounded over about +-e, and
// far from it the error falls as e^2.
//   sp(x, e)     = (x + sqrt(x^2 + e^2))/2          ~ max(x, 0); sp(0) = e/2, error e^2/(4|x|) for |x| >> e
//   sabs(x, e)   = sqrt(x^2 + e^2)                  ~ |x|; error e^2/(2|x|)
//   sclamp(u, e) = (sqrt(u^2 + e^2) - sqrt((u - 1)^2 + e^2) + 1)/2   ~ min(max(u, 0), 1)
//   smin(a, b, e) = (a + b - sqrt((a - b)^2 + e^2))/2 ~ min(a, b);  smax likewise
//   sstep(x, e)  = (1 + x/sqrt(x^2 + e^2))/2         ~ 0 for x < 0, 1 for x > 0 (the slope of sp)
//   softplus(x, e) = e*ln(1 + exp(x/e))              ~ max(x, 0) with an exponential tail e*exp(-|x|/e)
//                  (where a tail e^2/(4|x|) is too much: a diode's reverse current), written
//                  max(x, 0) + e*ln(1 + exp(-|x|/e)) so that exp never overflows
use "ports.nut";

/// The smooth functions above, inherited by the elements that need them
/// (`class ReliefValve super HydFourPort, Smooth`).
class Smooth {
  fun sp(x, e) = 0.5*(x + sqrt(x^2 + e^2));
  fun sabs(x, e) = sqrt(x^2 + e^2);
  fun sclamp(u, e) = 0.5*(sqrt(u^2 + e^2) - sqrt((u - 1)^2 + e^2) + 1);
  fun smin(a, b, e) = 0.5*(a + b - sqrt((a - b)^2 + e^2));
  fun smax(a, b, e) = 0.5*(a + b + sqrt((a - b)^2 + e^2));
  fun sstep(x, e) = 0.5*(1 + x/sqrt(x^2 + e^2));
  fun softplus(x, e) = max(x, 0) + e*log(1 + exp(-abs(x)/e));
}

/// The turbulent orifice law of every valve edge, regularised through
/// dp = 0 (as OrificeLaw in hydraulics.nut, with a fixed transition drop):
///   q(dp, A, rho) = Cd*A*sqrt(2/rho)*dp/(dp^2 + pcr^2)^(1/4)
/// = Cd*A*sqrt(2|dp|/rho)*sign(dp) within (pcr/dp)^2/4 for |dp| >> pcr,
/// laminar (Q proportional to dp) below.  rho is the liquid's density at
/// the edge's mean pressure.
class EdgeLaw super Smooth {
  param Cd = 0.62 "discharge coefficient [-]; sharp edge, turbulent (Merritt 1967)";
  param pcr = 5e4 "laminar/turbulent transition pressure drop [Pa]; regularisation, 0.05 MPa (error (pcr/dp)^2/4: 6e-6 at 10 bar)";
  fun q(dp, A, rho) = Cd*A*sqrt(2/rho)*dp/(dp^2 + pcr^2)^0.25;
}
