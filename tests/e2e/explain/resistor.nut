// One laminar resistor, p1 - p2 = R*Q, asked in every context, and two of
// them in series (tests/e2e/explain.sh checks the plans line by line).
class Resistor {
  param R = 1e9 "laminar resistance [Pa*s/m3]";
  var p1, p2, Q;
  alias left = (p1, Q), right = (p2, Q);
  rel p1 - p2 = R*Q;
}
class Series {
  var r1: Resistor, r2: Resistor(R = 3e9);
  var ps, pt;
  rel r1.right = r2.left;
  rel ps = r1.p1;
  rel pt = r2.p2;
}
task y on Resistor { given p1 = 10e6, p2 = 4e6; find Q; static; }
task g on Resistor { given p1 = 10e6, Q = 2e-3; find p2; static; }
task h on Resistor { given Q = 2e-3, p2 = 4e6; find p1; static; }
task z on Resistor { given Q = 2e-3; find p1, p2; static; }
task loop on Series { given ps = 10e6, pt = 2e6; find r1.Q, r1.p2; static; }
task chain on Series { given ps = 10e6, r1.Q = 2e-3; find pt; static; }
