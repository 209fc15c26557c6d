// An input whose time derivatives enter the model: the end x of a mass m
// on a ground spring k0, with a spring k and a damper c2 in series behind
// it, is given, and the force F that moves it is found.  With x given, v =
// der(x) and der(v) are the signal's derivatives: in the frequency domain
// s x and s^2 x.  F/x = m s^2 + k0 + k c2 s/(c2 s + k) (the series pair's
// state y remains); the inverse task finds x from F.
class Drive {
  param m = 2, k0 = 400, k = 800, c2 = 40;
  var x = 0.01, v = 0, y = 0.01, F, Fs;
  rel der(x) = v;
  rel m*der(v) = F - Fs - k0*x;
  rel Fs = k*(x - y);
  rel c2*der(y) = Fs;
}
task stiff on Drive { given x = 0.01; find F; frequency(f1 = 0.1, f2 = 100, n = 13); }
task comp on Drive { given F = 4; find x; frequency(f1 = 0.1, f2 = 100, n = 13); }
task stiffpoles on Drive { given x = 0.01; find F; linear; }
