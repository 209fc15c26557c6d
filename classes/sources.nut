// sources.nut -- the ends of a hydraulic circuit and what measures it:
// tank, pressure and flow sources, volumes (nodes with capacity), sensors.
//
// A connection (rel a.right = b.left) equates the two ports' variables, so
// the flow of a port is signed by its side: it enters an element at a left
// port and leaves at a right one.  A source therefore has a right port
// (the flow it delivers leaves it), a sink (the tank the return line ends
// in) a left port (the flow it takes enters it); a tank that a pump draws
// from is a SuctionTank (right port).
use "ports.nut";
use "liquids.nut";

/// Hydraulic source base: one right port, pressure p2 and flow Q2 leaving.
class HydSourcePort super Element {
  var p2 "pressure at the port [Pa], gauge", Q2 "flow leaving at the port [m3/s]";
  alias right = (p2, Q2) "hydraulic port (A2 = p2, B2 = Q2)";
}

/// Tank (return): the flow entering it is taken at the tank pressure pT.
class Tank super HydTwoPort {
  param pT = 0 "tank pressure [Pa], gauge; 0: vented to the atmosphere";
  rel p1 = pT;
}

/// Tank the pump draws from: the flow leaving it at the tank pressure pT.
class SuctionTank super HydSourcePort {
  param pT = 0 "tank pressure [Pa], gauge; 0: vented to the atmosphere";
  rel p2 = pT;
}

/// Ideal pressure source: p2 = ps whatever the flow (a task may give p2
/// as a signal instead of ps).
class PressureSource super HydSourcePort {
  param ps = 21e6 "source pressure [Pa]; PHYSICS.md classic supply 21 MPa";
  rel p2 = ps;
}

/// Ideal flow source: Q2 = Qs whatever the pressure.
class FlowSource super HydSourcePort {
  param Qs = 1e-4 "delivered flow [m3/s]; generic placeholder (6 L/min), set per instance";
  rel Q2 = Qs;
}

/// Volume node with three ports (a hose or manifold's capacity where three
/// lines meet): Q1 enters at the left, Q2 leaves at the right, Q3 leaves
/// at the branch; der(p) = E(p)/V*(Q1 - Q2 - Q3).
class Volume3 super HydFourPort {
  param V = 1e-4 "volume [m3]; generic placeholder, set per instance";
  param p0 = 0 "start pressure [Pa]; start value, set per task";
  var oil: Liquid;
  var p = p0 "pressure [Pa]", p3 "branch pressure [Pa]", Q3 "flow leaving at the branch [m3/s]";
  alias branch = (p3, Q3) "branch port";
  rel p1 = p;
  rel p2 = p;
  rel p3 = p;
  rel der(p) = (Q1 - Q2 - Q3)/(oil.beta(p)*V);
}

/// Volume node where two flows enter (ports in1, in3: left) and two leave
/// (out2, out4: right), as a low-pressure side gathering a motor's return
/// and a charge flow: der(p) = E(p)/V*(Q1 + Q3 - Q2 - Q4).  A port left
/// unused takes `rel n.Q4 = 0;`.
class Volume4 super HydFourPort {
  param V = 1e-4 "volume [m3]; generic placeholder, set per instance";
  param p0 = 0 "start pressure [Pa]; start value, set per task";
  var oil: Liquid;
  var p = p0 "pressure [Pa]", p3 "pressure at in3 [Pa]", Q3 "flow entering at in3 [m3/s]";
  var p4 "pressure at out4 [Pa]", Q4 "flow leaving at out4 [m3/s]";
  alias in3 = (p3, Q3) "second inflow port";
  alias out4 = (p4, Q4) "second outflow port";
  rel p1 = p;
  rel p2 = p;
  rel p3 = p;
  rel p4 = p;
  rel der(p) = (Q1 + Q3 - Q2 - Q4)/(oil.beta(p)*V);
}

/// Pressure sensor (transducer) at a port that takes no flow: y = p1, with
/// a first-order lag of time constant tau.
class PressureSensor super HydTwoPort {
  param tau = 1e-3 "time constant [s]; typical strain-gauge transducer, < 1 ms";
  var y = 0 "measured pressure [Pa]";
  rel Q1 = 0;
  rel tau*der(y) = p1 - y;
}

/// Flow sensor (flow meter) in a line: no pressure drop, y = Q.
class FlowSensor super HydFourPort {
  var y "measured flow [m3/s]";
  rel p2 = p1;
  rel Q2 = Q1;
  rel y = Q1;
}
