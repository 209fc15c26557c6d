// G(s) = K/(s (s + 1) (s + 2)) in a unity feedback loop: s^3 + 3 s^2 + 2 s + K = 0,
// stable for 0 < K < 6 (Routh), poles +-j sqrt(2) at K = 6.
class Loop3 {
  param K = 1;
  var r, e, x1 = 0, x2 = 0, x3 = 0;
  rel e = r - x1;
  rel der(x1) = x2;
  rel der(x2) = x3;
  rel der(x3) = K*e - 2*x2 - 3*x3;
}
task locus on Loop3 { given r = 0, K = sweep(0.5, 10.5, 11); find x1; linear; }
class MSD { param m = 2, k = 800, c = 3; var x = 0, v = 0, F; rel der(x) = v; rel m*der(v) = F - c*v - k*x; }
task spread on MSD { given F = 0, c = uniform(1, 40); find x; linear; samples = 20; seed = 3; }
