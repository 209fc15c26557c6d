// NUT's triangle: given two sides and the angle between them.  The law of
// cosines gives c directly; the angle sum and the law of sines hold alpha
// and beta together: an algebraic loop of two unknowns.
class Triangle {
  param pi = 3.141592653589793;
  var a, b, c, alpha = 0.5, beta, gamma, S;
  rel c^2 = a^2 + b^2 - 2*a*b*cos(gamma);
  rel alpha + beta + gamma = pi;
  rel a*sin(beta) = b*sin(alpha);
  rel S = a*b*sin(gamma)/2;
}

task sides on Triangle {
  given a = 3, b = 4, gamma = 1.0471975511965976;   // 60 degrees
  find c, S, alpha, beta;
  static;
}

// The same class asked the other way round: from c back to gamma.
task angle on Triangle {
  given a = 3, b = 4, c = 5;
  find gamma, S;
  static;
}
