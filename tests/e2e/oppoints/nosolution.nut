// A loop without a real solution: x = sqrt(y) >= 0 and y = -1 - x.
class Impossible {
  var x, y;
  rel x = sqrt(y);
  rel y + x + 1 = 0;
}
task none on Impossible { find x, y; static; }
