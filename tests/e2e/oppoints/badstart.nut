// A start value that is not a number.
class Drain {
  param y0 = -1;
  var y = sqrt(y0);
  rel der(y) = -y;
}
task drain on Drain { find y; transient(t1 = 1, dt = 0.5); }
