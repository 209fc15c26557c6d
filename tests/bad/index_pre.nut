// error: tests/bad/index_pre.nut:6:3: error: the constraint between states b = pre(a) + 1 (tests/bad/index_pre.nut:6) needs the time derivative of this relation, but it holds pre(), which nutc cannot differentiate; write the relation for the derivatives (der(...)) yourself, or remove the constraint
class Tied {
  var a = 0, b = 1;
  rel der(a) = 1;
  rel der(b) = 2;
  rel b = pre(a) + 1;
}
task run on Tied { find a, b; transient(t1 = 1, dt = 0.5); }
