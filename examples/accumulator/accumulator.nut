// accumulator.nut -- an accumulator charging circuit with an unloading
// valve (docs/accumulator.md): a fixed pump charges a gas-charged
// accumulator through a check valve; when the accumulator reaches the
// cut-out pressure the unloading valve, piloted by it, returns the pump's
// flow to the tank at low pressure and the check valve holds the charge.
// A consumer (a pressure-compensated flow-control valve) draws from the
// accumulator.
//
//   SuctionTank -> Pump -> outlet volume --> CheckValve --> tee --> FlowControlValve -> Tank
//                              |                              |
//                        UnloadingValve -> Tank          Accumulator  (pilot: the accumulator's pressure)
use "valves.nut";
use "pumps.nut";
use "actuators.nut";
use "sources.nut";
use "hydraulics.nut";

/// The circuit: pump 8 cm3/rev at 1500 rpm (12 L/min), accumulator 4 L
/// pre-charged to 9 MPa (adiabatic, n = 1.4), cut-out 18 MPa, cut-in 15 MPa,
/// a consumer of 1.8 L/min (a 1.1 mm2 metering orifice at 0.8 MPa).
class AccumulatorCircuit super Element {
  param n_rpm = 1500 "pump speed [rpm]";
  param pcut = 18e6 "cut-out pressure [Pa]";
  param pcutin = 15e6 "cut-in pressure [Pa]";
  var oil: HLP46(T = 50);
  var suction: SuctionTank;
  var pump: Pump(Vg = 8e-6, Cl = 1e-12);
  var outlet: Volume3(oil = oil, V = 0.2e-3, p0 = 9.2e6) "pump outlet and hose";
  var unload: UnloadingValve(oil = oil, pset = pcut, pin = pcutin, dpb = 0.5e6, Amax = 20e-6);
  var unloadTank: Tank;
  var check: CheckValve(oil = oil, pcrack = 0.1e6, dpo = 0.3e6, Amax = 20e-6);
  var tee: Tee;
  var acc: Accumulator(V0 = 4e-3, p0 = 9e6, n = 1.4, pst = 9.1e6);
  var consumer: FlowControlValve(oil = oil, Am = 1.1e-6, dpc = 0.8e6);
  var tank: Tank;
  rel pump.om = n_rpm*2*pi/60;
  rel suction.right = pump.left;
  rel pump.right = outlet.left;
  rel outlet.branch = unload.left;
  rel unload.right = unloadTank.left;
  rel outlet.right = check.left;
  rel check.right = tee.left;
  rel tee.branch = acc.left;
  rel tee.right = consumer.left;
  rel consumer.right = tank.left;
  rel unload.pp = acc.p1;
}

/// Charging from just above the pre-charge to cut-out, unloaded down to
/// cut-in, charging again: the duty cycle of the pump.
task charge on AccumulatorCircuit {
  find acc.p1, acc.Vo, outlet.p, unload.s, check.Q, unload.Q, consumer.Q, pump.T;
  transient(t1 = 60, dt = 0.05, method = cvode, rtol = 1e-8, atol = 1e-12);
}
