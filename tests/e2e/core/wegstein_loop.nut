// An algebraic loop solved by Wegstein iteration when the task asks:
// x = cos(y), y = x/2 + 0.3 (each relation solved for one tear: x = G(x)).
// Reference: Newton on the same loop (the task below without `loops`).
class Pair {
  var x = 1, y, s;
  rel x = cos(y);
  rel y = x/2 + s;
}
task fixed on Pair { given s = 0.3; find x, y; transient(t1 = 0.1, dt = 0.05, loops = wegstein); }
task newton on Pair { given s = 0.3; find x, y; transient(t1 = 0.1, dt = 0.05); }
// the static triangle's alpha/beta loop by Wegstein: same answer as Newton's
class Triangle {
  param pi = 3.141592653589793;
  var a, b, c, alpha = 0.5, beta, gamma;
  rel c^2 = a^2 + b^2 - 2*a*b*cos(gamma);
  rel alpha + beta + gamma = pi;
  rel a*sin(beta) = b*sin(alpha);
}
task tri on Triangle { given a = 3, b = 4, gamma = 1.0471975511965976; find alpha, beta; static(loops = wegstein); }
