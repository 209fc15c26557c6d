// valves.nut -- fluid-power valves: check, relief, reducing, flow control,
// 4/3 directional.  Pressures gauge [Pa], flows [m3/s].
//
// Every metering edge is the regularised orifice law of EdgeLaw (smooth.nut)
// with an area that the valve's element sets: a spring-loaded poppet, a
// pressure-balanced spool, a spool shift.  The areas open through smooth
// ramps (sp, sclamp of smooth.nut) instead of max/min corners, so each valve
// is differentiable everywhere and works in every form the planner gives it
// (pressure in and flow out, flow in and pressure out, ...).  The smoothing
// widths are parameters; their defaults are small against the valve's own
// scales (a pressure band, a stroke) and the error they make is stated with
// each class.  Each valve leaks through a small area Aleak when closed, so
// that a closed valve still has a finite slope (a closed-centre valve in a
// Newton solve would otherwise leave its port pressures undetermined).
use "ports.nut";
use "liquids.nut";
use "smooth.nut";

/// Check valve with cracking pressure (a spring-loaded ball or poppet,
/// static: no poppet dynamics).  Flow from the left port (inlet) to the
/// right (outlet); the flow area rises from Aleak at dp <= pcrack to
/// Aleak + Amax at dp >= pcrack + dpo, linearly between:
///   A = Aleak + Amax*sclamp((dp - pcrack)/dpo, e),  Q = q(dp, A, rho).
/// sclamp rounds the two corners over e*dpo (default 2 % of the opening band).
/// Forms (tests/e2e/library.sh): Y (both pressures given: the flow), H (the
/// flow and the outlet pressure given: the inlet pressure).
class CheckValve super HydFourPort, EdgeLaw {
  param pcrack = 0.1e6 "cracking pressure [Pa]; typical 0.05-0.5 MPa (e.g. Bosch Rexroth S-type check valves, 0.05/0.15/0.3/0.5 MPa springs)";
  param dpo = 0.3e6 "pressure rise from cracking to full opening [Pa]; assumption";
  param Amax = 20e-6 "full flow area [m2]; generic placeholder (a 5 mm seat), set per instance";
  param Aleak = 1e-12 "leakage area when closed [m2]; regularisation (~5e-8 m3/s at 10 MPa)";
  param e = 0.02 "corner smoothing, fraction of the opening band [-]; regularisation";
  var oil: Liquid;
  var Q "flow from left to right [m3/s]", A "flow area [m2]";
  rel A = Aleak + Amax*sclamp((p1 - p2 - pcrack)/dpo, e);
  rel Q = q(p1 - p2, Aleak + Amax*sclamp((p1 - p2 - pcrack)/dpo, e), oil.rho(0.5*(p1 + p2)));
  rel Q1 = Q;
  rel Q2 = Q;
}

/// Direct-operated pressure relief valve with poppet dynamics: a poppet of
/// seat diameter ds held on its seat by a spring of rate k preloaded to the
/// set (cracking) pressure pset; the inlet (left port) pressure lifts it
/// against the spring and the outlet (right, tank) pressure:
///   m*der(v) = As*(p1 - p2) - As*pset - k*x - b*v - Fseat - Fstop,  der(x) = v,
///   A = Aleak + pi*ds*sp(x, ex)  (curtain area),  Q = q(p1 - p2, A, rho),
/// As = pi*ds^2/4.  The seat (x < 0) and the lift stop (x > xmax) are stiff
/// springs kst (smooth, sp).  In a static task the poppet is balanced:
/// x = As*(p1 - p2 - pset)/k while open, so the pressure override is
/// k*x/As, the flow Q = Cd*pi*ds*x*sqrt(2*dp/rho).  Flow forces on the
/// poppet and hysteresis are not modelled.  Natural frequency sqrt(k/m).
/// Forms (tests/e2e/library.sh): Y (the flow at a pressure), H (the pressure
/// at which it passes a flow: the override).
class ReliefValve super HydFourPort, EdgeLaw {
  param pset = 20e6 "set (cracking) pressure [Pa]; generic placeholder, set per instance";
  param ds = 6e-3 "seat diameter [m]; generic placeholder, set per instance";
  param As = pi*ds^2/4 "seat area [m2]; derived";
  param k = 2e5 "spring rate [N/m]; generic placeholder: 1 MPa override per 0.14 mm lift at ds = 6 mm";
  param m = 0.02 "poppet and spring moving mass [kg]; assumption (sqrt(k/m) = 3.2e3 rad/s)";
  param b = 40 "viscous damping of the poppet [N*s/m]; assumption (damping ratio 0.3 at the defaults)";
  param xmax = 2e-3 "lift at the stop [m]; assumption";
  param kst = 1e8 "seat and stop stiffness [N/m]; regularisation, 500 k";
  param ex = 1e-7 "smoothing of the opening near the seat [m]; regularisation (0.05 um curtain at x = 0)";
  param Aleak = 1e-12 "leakage area when seated [m2]; regularisation";
  var oil: Liquid;
  var x = 0 "poppet lift [m]", v = 0 "poppet velocity [m/s]";
  var Q "flow from inlet to outlet [m3/s]", A "flow area [m2]", Fs "seat and stop force on the poppet [N]";
  rel der(x) = v;
  rel Fs = kst*(sp(-x, ex) - sp(x - xmax, ex));
  rel m*der(v) = As*(p1 - p2 - pset) - k*x - b*v + Fs;
  rel A = Aleak + pi*ds*sp(x, ex);
  rel Q = q(p1 - p2, Aleak + pi*ds*sp(x, ex), oil.rho(0.5*(p1 + p2)));
  rel Q1 = Q;
  rel Q2 = Q;
}

/// Pressure relief valve, static characteristic (no poppet state): the
/// area grows linearly from the cracking pressure pset to Amax at
/// pset + dpo (the pressure override at full opening), as CheckValve.
/// Use it where the poppet's kHz dynamics are not of interest.
class ReliefValveStatic super CheckValve {
  param pcrack = 20e6 "cracking pressure [Pa]; generic placeholder, set per instance";
  param dpo = 1e6 "pressure override to full opening [Pa]; assumption (5 % of 20 MPa)";
}

/// Pressure-reducing valve (direct-operated, 2-way, static): the outlet
/// (right port) pressure p2 acts on the spool against the spring set to
/// pset; the inlet edge (left port to right) is fully open (Amax) while
/// p2 <= pset - dpb and closes linearly to Aleak at p2 = pset:
///   A = Aleak + Amax*sclamp((pset - p2)/dpb, e),  Q = q(p1 - p2, A, rho).
/// The outlet pressure is held within the band [pset - dpb, pset] while
/// the supply exceeds it and the flow the valve can pass meets the demand.
class ReducingValve super HydFourPort, EdgeLaw {
  param pset = 5e6 "outlet pressure at which the valve closes [Pa]; generic placeholder, set per instance";
  param dpb = 0.5e6 "regulation band: fully open at pset - dpb [Pa]; assumption";
  param Amax = 10e-6 "full flow area [m2]; generic placeholder, set per instance";
  param Aleak = 1e-12 "leakage area when closed [m2]; regularisation";
  param e = 0.02 "corner smoothing, fraction of the band [-]; regularisation";
  var oil: Liquid;
  var Q "flow from inlet to outlet [m3/s]", A "flow area [m2]";
  rel A = Aleak + Amax*sclamp((pset - p2)/dpb, e);
  rel Q = q(p1 - p2, Aleak + Amax*sclamp((pset - p2)/dpb, e), oil.rho(0.5*(p1 + p2)));
  rel Q1 = Q;
  rel Q2 = Q;
}

/// Pressure-compensated flow-control valve (2-way, static): a metering
/// orifice Am behind a compensator that holds the drop across it at dpc,
/// so the flow is Qset = Cd*Am*sqrt(2*dpc/rho) whatever the load, once the
/// valve's drop exceeds dpc; below, the compensator is wide open and the
/// metering orifice alone passes q(dp, Am):
///   Q = q(smin(dp, dpc, e*dpc), Am, rho).
/// smin rounds the corner over e*dpc (at dp = dpc the flow is 2.5 % low at
/// e = 0.1, within 0.13 % of q(dpc, Am, rho) from dp = 2*dpc on).  Reverse flow is through the
/// metering orifice alone.
class FlowControlValve super HydFourPort, EdgeLaw {
  param Am = 2e-6 "metering orifice area [m2]; generic placeholder, set per instance";
  param dpc = 0.8e6 "compensator drop (the metering edge's regulated drop) [Pa]; typical 0.6-1 MPa (e.g. Bosch Rexroth 2FRM, 'minimum pressure difference')";
  param e = 0.1 "corner smoothing, fraction of dpc [-]; regularisation";
  var oil: Liquid;
  var Q "flow from inlet to outlet [m3/s]", dpm "drop across the metering orifice [Pa]";
  rel dpm = smin(p1 - p2, dpc, e*dpc);
  rel Q = q(smin(p1 - p2, dpc, e*dpc), Am, oil.rho(0.5*(p1 + p2)));
  rel Q1 = Q;
  rel Q2 = Q;
}

/// 4/3 directional control valve, proportional (spool shift xv an input).
/// Ports P (supply) and B are left ports (flow enters the valve there), A
/// and T (tank) right ports (flow leaves): with xv > 0 oil flows P -> A and
/// B -> T, so a chain supply -> valve -> cylinder -> valve -> tank carries
/// its flows through with the multi-port convention of ports.nut.
/// Four metering edges, each an orifice of area w*sp(opening, ex) + Aleak:
///   P->A opening  xv - uPA,   B->T  xv - uBT,   P->B  -xv - uPB,   A->T  -xv - uAT,
/// u > 0 an overlap (the edge opens after the spool has moved u), u < 0 an
/// underlap (open at centre).  A centre passage P->T of width gradient wPT
/// opens as sp(uPT - |xv|) (tandem centre).  Centre types by the overlaps:
///   closed (all u > 0, wPT = 0)   open (all u < 0)
///   tandem (u > 0, wPT > 0)       float (uAT, uBT < 0, uPA, uPB > 0).
/// Flows: QP = Q_PA + Q_PB + Q_PT,  QA = Q_PA - Q_AT,  QB = Q_BT - Q_PB,
///        QT = Q_BT + Q_AT + Q_PT  (so QP + QB = QA + QT: volume is kept).
/// Nominal flow of one edge at opening x: Cd*w*x*sqrt(2*dp/rho); a
/// datasheet's rated flow Qn at dpn per edge gives w = Qn/(Cd*xmax*sqrt(2*dpn/rho)).
/// Forms (tests/e2e/library.sh): YC/D (every pressure given: the four
/// flows), GD/- (work ports blocked, QA = QB = 0: their pressures).
class DirectionalValve43 super Element, EdgeLaw {
  param w = 8e-3 "area gradient of each edge (port width) [m/m]; generic placeholder (NG6 size: ~25 L/min at 3.5 MPa per edge with xmax = 1 mm)";
  param xmax = 1e-3 "spool stroke to full opening [m]; documentation (the shift is an input)";
  param uPA = 20e-6 "overlap of edge P->A [m]; positive: overlap; closed centre with 20 um";
  param uBT = 20e-6 "overlap of edge B->T [m]; as uPA";
  param uPB = 20e-6 "overlap of edge P->B [m]; as uPA";
  param uAT = 20e-6 "overlap of edge A->T [m]; as uPA";
  param wPT = 0 "area gradient of the centre passage P->T [m/m]; 0: none (tandem centre: > 0)";
  param uPT = 0.2e-3 "shift at which the centre passage closes [m]; tandem centre only";
  param ex = 1e-6 "smoothing of every edge's opening [m]; regularisation (a 0.5 um opening at the edge)";
  param Aleak = 1e-12 "leakage area of a closed edge [m2]; regularisation";
  var oil: Liquid;
  var xv "spool shift [m]";
  var pP "supply pressure [Pa]", QP "flow entering at P [m3/s]";
  var pA "port A pressure [Pa]", QA "flow leaving at A [m3/s]";
  var pB "port B pressure [Pa]", QB "flow entering at B [m3/s]";
  var pT "tank pressure [Pa]", QT "flow leaving at T [m3/s]";
  var QPA "flow P->A [m3/s]", QBT "flow B->T [m3/s]", QPB "flow P->B [m3/s]", QAT "flow A->T [m3/s]", QPT "flow P->T [m3/s]";
  alias P = (pP, QP) "supply port (left)";
  alias A = (pA, QA) "work port A (right)";
  alias B = (pB, QB) "work port B (left)";
  alias T = (pT, QT) "tank port (right)";
  fun edge(pa, pb, x) = q(pa - pb, Aleak + w*sp(x, ex), oil.rho(0.5*(pa + pb)));
  rel QPA = edge(pP, pA, xv - uPA);
  rel QBT = edge(pB, pT, xv - uBT);
  rel QPB = edge(pP, pB, -xv - uPB);
  rel QAT = edge(pA, pT, -xv - uAT);
  rel QPT = q(pP - pT, Aleak + wPT*sp(uPT - sabs(xv, ex), ex), oil.rho(0.5*(pP + pT)));
  rel QP = QPA + QPB + QPT;
  rel QA = QPA - QAT;
  rel QB = QBT - QPB;
  rel QT = QBT + QAT + QPT;
}

/// Proportional 4/3 valve with its spool dynamics: the command u (-1 ... 1,
/// the solenoid's normalised current) moves the spool through a second-order
/// lag of natural frequency wv and damping zv to xv = xmax*u; the shift is
/// limited smoothly at +-xmax (sclamp).  Typical direct-operated
/// proportional valves: 90-degree phase at 20-60 Hz.
class ProportionalValve43 super DirectionalValve43 {
  param wv = 2*pi*40 "spool natural frequency [rad/s]; typical proportional valve, 90 deg at ~40 Hz (assumption)";
  param zv = 0.7 "spool damping ratio [-]; assumption";
  var u "command [-], -1 ... 1", xs = 0 "spool shift before the stroke limit [m]", vs = 0 "spool velocity [m/s]";
  rel der(xs) = vs;
  rel der(vs) = wv^2*(xmax*u - xs) - 2*zv*wv*vs;
  rel xv = xmax*(2*sclamp((xs/xmax + 1)/2, 0.01) - 1);
}

/// Unloading valve (pilot-operated, 2-way) with its switching hysteresis:
/// a pilot pressure pp (the accumulator's, through a pilot line that takes
/// no flow) opens the pump's outlet (left port) to the tank (right port)
/// at the cut-out pressure pset and lets it close again only at the cut-in
/// pressure pin < pset.  The hysteresis is the differential pilot piston's
/// feedback, written as a smooth bistable lag of the spool's opening s in
/// [0, 1] (switching time tau):
///   tau*der(s) = sclamp((pp - pset + (pset - pin + dpb)*s)/dpb, e) - s,
///   A = Aleak + Amax*s,  Q = q(p1 - p2, A, rho).
/// Closed (s = 0) it opens once pp > pset; open (s = 1) it stays open while
/// pp > pin; between the two pressures both are steady.
/// With the pump's outlet unloaded the check valve behind it closes and the
/// accumulator feeds the circuit until its pressure has fallen to pin.
class UnloadingValve super HydFourPort, EdgeLaw {
  param pset = 18e6 "cut-out pressure [Pa]; generic placeholder, set per instance";
  param pin = 15e6 "cut-in pressure [Pa]; generic placeholder (a 17 % differential; typical 10-20 %)";
  param dpb = 0.5e6 "opening band of the pilot [Pa]; assumption";
  param tau = 0.01 "switching time of the spool [s]; assumption";
  param Amax = 20e-6 "full flow area [m2]; generic placeholder, set per instance";
  param Aleak = 1e-12 "leakage area when closed [m2]; regularisation";
  param e = 0.02 "corner smoothing, fraction of the band [-]; regularisation";
  param s0 = 0 "start opening [-]; start value (0: closed)";
  var oil: Liquid;
  var pp "pilot pressure [Pa]", s = s0 "spool opening [-]", Q "flow from the pump's outlet to the tank [m3/s]", A "flow area [m2]";
  rel tau*der(s) = sclamp((pp - pset + (pset - pin + dpb)*s)/dpb, e) - s;
  rel A = Aleak + Amax*s;
  rel Q = q(p1 - p2, Aleak + Amax*s, oil.rho(0.5*(p1 + p2)));
  rel Q1 = Q;
  rel Q2 = Q;
}
