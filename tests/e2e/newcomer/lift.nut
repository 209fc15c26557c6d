// tests/e2e/newcomer.sh: a model a newcomer writes from docs/classes.md.
// A lifting cylinder: a fixed pump at 1500 rpm, a relief valve at 16 MPa,
// a proportional 4/3 valve and a 63/36 cylinder lifting 2000 kg.
use "hydraulics.nut";
use "valves.nut";
use "pumps.nut";
use "actuators.nut";
use "sources.nut";
use "drives.nut";
use "liquids.nut";

class Lift {
  var oil: HLP46;
  var suc: SuctionTank;
  var pump: Pump(Vg = 10e-6);
  var node: Volume3(oil = oil, V = 0.5e-3, p0 = 0);
  var relief: ReliefValveStatic(oil = oil, pcrack = 16e6, Amax = 30e-6);
  var rt: Tank;
  var valve: ProportionalValve43(oil = oil, w = 8e-3);
  var vt: Tank;
  var cyl: Cylinder(oil = oil, D = 63e-3, d = 36e-3, s = 0.5, x0 = 0.1);
  var load: GravityLoad(m = 2000);
  var om "pump speed [rad/s]", u "valve command [-]";
  rel pump.om = om;
  rel valve.u = u;
  rel suc.right = pump.left;
  rel pump.right = node.left;
  rel node.branch = relief.left;
  rel relief.right = rt.left;
  rel node.right = valve.P;
  rel valve.A = cyl.left;
  rel cyl.right = valve.B;
  rel valve.T = vt.left;
  rel cyl.rod = load.left;
}

task raise on Lift {
  given om = 157.08, u = step(0, 1, 0.05);
  find cyl.x, cyl.v, node.p, cyl.pA, cyl.pB, relief.Q;
  transient(t1 = 1.5, dt = 1e-3, method = cvode);
}

// the valve closed in mid-stroke: the leaking edges let the load creep down,
// so there is no operating point to linearise at
task creep on Lift(node.p0 = 16e6, cyl.pA0 = 6.3e6) {
  given om = 157.08, u = 0;
  find cyl.v, cyl.x;
  transient(t1 = 10, dt = 5, method = cvode);
}
task poles on Lift {
  given om = 157.08, u = 0;
  find cyl.x;
  linear(inputs = (u));
}

// at rest on the retracted stop, the valve closed: the pump's flow all over
// the relief valve, the closed edges' equal leaks hold both chambers at half
// the supply, and the stop carries the rest of the weight
task hold on Lift(cyl.x0 = -1.1e-5, node.p0 = 16e6, cyl.pA0 = 8e6, cyl.pB0 = 8e6) {
  given om = 157.08, u = 0;
  find node.p, cyl.pA, cyl.pB, cyl.x, relief.Q;
  static;
}
