// coil.nut -- the solenoid of an on/off valve on a 24 V supply (docs/coil.md):
// a reverse-polarity diode, the cable's resistance, a buffer capacitor at the
// valve's connector and the coil (inductance and winding resistance).
// Switched on at t = 0 the capacitor takes an inrush through the diode and the
// cable, then the coil's current rises with its time constant L/R to the
// holding current.  A task swaps the voltage source for a current source
// (a current-regulated valve amplifier) by class choice.
//
//   VoltageSource 24 V (or CurrentSource) -> Diode -> Resistor (cable) -> ElecNode -> Inductor -> Resistor (winding) -> Ground
//                                                                              | branch: Capacitor -> Ground
use "circuits.nut";

/// Coil 0.2 H / 24 Ohm (1 A at 24 V), cable 2 x 10 m of 0.75 mm2 (0.5 Ohm),
/// buffer 100 uF, a 1 A silicon rectifier diode.
class Coil super Element {
  var supply: ElecSourcePort "the supply: a VoltageSource or a CurrentSource";
  var guard: Diode "reverse-polarity protection";
  var cable: Resistor(R = 0.5) "cable, there and back";
  var node: ElecNode "the valve's connector";
  var buffer: Capacitor(C = 100e-6) "buffer capacitor at the connector";
  var g1: Ground;
  var coil: Inductor(L = 0.2) "the coil's inductance";
  var winding: Resistor(R = 24) "the coil's winding resistance";
  var g2: Ground;
  rel supply.right = guard.left;
  rel guard.right = cable.left;
  rel cable.right = node.left;
  rel node.branch = buffer.left;
  rel buffer.right = g1.left;
  rel node.right = coil.left;
  rel coil.right = winding.left;
  rel winding.right = g2.left;
}

/// Switching on at 24 V: the inrush into the buffer, the coil's current rising.
task switch_on on Coil(supply: VoltageSource(U0 = 24)) {
  find coil.I, buffer.uc, guard.I, node.U1;
  transient(t1 = 0.05, dt = 1e-5, method = cvode, rtol = 1e-9, atol = 1e-12);
  plot coil.I [A];
  plot buffer.uc [V];
}

/// The holding point at 24 V: the coil's current, the drops along the way.
task hold on Coil(supply: VoltageSource(U0 = 24)) {
  find coil.I, node.U1, guard.I, supply.U2;
  static;
}

/// The holding point with a current-regulated amplifier at 0.8 A: the
/// voltage it must give.
task hold_current on Coil(supply: CurrentSource(I0 = 0.8)) {
  find coil.I, node.U1, supply.U2;
  static;
}
