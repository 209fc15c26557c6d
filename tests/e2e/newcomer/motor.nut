// tests/e2e/newcomer.sh: a second model a newcomer writes from docs/classes.md.
// A valve-controlled hydraulic motor with a PI speed loop: a 21 MPa supply,
// a proportional 4/3 valve, a 20 cm3/rev motor driving an inertia against a
// load torque; the controller's output is the valve command.
use "valves.nut";
use "pumps.nut";
use "sources.nut";
use "mechanics.nut";
use "control.nut";
use "liquids.nut";

class SpeedDrive {
  var oil: HLP46;
  var supply: PressureSource(ps = 21e6);
  var valve: ProportionalValve43(oil = oil);
  var tank: Tank;
  var motor: Motor(Vg = 20e-6);
  var shaft: Inertia(J = 0.05);
  var pi: PI(kp = 0.02, ki = 0.2, lo = -1, hi = 1);
  var lineA: Volume3(oil = oil, V = 2e-4);
  var lineB: Volume3(oil = oil, V = 2e-4);
  var wref "speed reference [rad/s]", TL "load torque [N*m]";
  rel supply.right = valve.P;
  rel valve.A = lineA.left;
  rel lineA.right = motor.left;
  rel lineA.Q3 = 0;
  rel motor.right = lineB.left;
  rel lineB.right = valve.B;
  rel lineB.Q3 = 0;
  rel valve.T = tank.left;
  rel motor.shaft = shaft.left;
  rel shaft.T2 = TL;
  rel pi.r = wref;
  rel pi.ym = shaft.om;
  rel valve.u = pi.y;
}

task load_sweep on SpeedDrive {
  given wref = 100, TL = sweep(0, 40, 3);
  find shaft.om, motor.Q, lineA.p, lineB.p;
  static;
}

// its poles at TL = 20: Newton from zero pressures stalls (docs/simulation.md),
// so the start values are the static task's point, rounded as read
task poles on SpeedDrive(lineA.p0 = 13.9e6, lineB.p0 = 7.1e6, shaft.om = 100, pi.xi = 0.54) {
  given wref = 100, TL = 20;
  find shaft.om;
  linear(inputs = (wref, TL));
}

// start = static from zero pressures: the equilibrium solve stalls (docs/simulation.md);
// its message must read whole even when the first solver left no words of its own
task settle on SpeedDrive {
  given wref = 100, TL = 20;
  find shaft.om;
  transient(t1 = 0.1, dt = 1e-4, start = static, method = cvode);
}
