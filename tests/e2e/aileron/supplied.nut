// supplied.nut -- a static task of the aileron on its hydraulic supply
// (examples/aileron/supply.nut) for tests/e2e/supply.sh: the servo at rest
// with Uin = 0 and no load, the pump, relief valve, accumulator and lines
// at their operating point, every unknown solved together (86 of them).
use "../../../examples/aileron/supply.nut";

task supplied_static on SuppliedEhpcs {
  given e.T = 0, e.Uin = 0;
  find e.fi, e.pp, e.pt, e.Qp, e.Qt, pump.p2, pump.Q2, relief.Q, acc.Q1;
  static;
}
