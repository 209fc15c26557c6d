// Where the aileron's position loop becomes unstable: the poles at rest
// (Uin = 0, T = 0) for position gains Kf from 1 to 20 A/m, each point a
// linear model (docs/aileron.md, "Where the loop becomes unstable").  The
// study's rows are each point's rightmost and least damped poles; the
// note at the end gives the gain where the rightmost pole crosses the
// imaginary axis, refined between the two points that bracket it.
use "aileron.nut";

task kf_locus on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6, par.Kf = sweep(1, 20, 20);
  find fi;
  linear(inputs = (Uin));
}
