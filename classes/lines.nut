// lines.nut -- hydraulic lines (pipes, hoses) with their capacity: a lumped
// line (resistance, inertance, capacitance) and a line with distributed
// parameters as a chain of N such segments.
//
// Each segment is a Line of hydraulics.nut (laminar and turbulent
// resistance, inertance 4*rho*l/(pi*d^2)) followed by the segment's volume
// (pi*d^2/4 * length, the liquid's compressibility and the wall's in series:
// 1/Ee = 1/E(p) + 1/Ewall).  Its left port takes a pressure and gives the
// flow (the inertance's state), its right port gives the volume's pressure:
// so a line starts at something that sets the pressure (a source, a volume
// node, a pump's outlet volume) and ends at something that takes the flow
// (a valve, an orifice, a cylinder chamber, a closed end).
//
// Wave speed c = sqrt(Ee/rho).  A chain of N segments of length l/N with
// the last volume halved is the second-order discretisation of the wave
// equation: with the pressure set at the left end and the right end closed,
// its first resonance is
//   f1(N) = f1*(4N/pi)*sin(pi/(4N)),  f1 = c/(4*l)  (the quarter-wave pipe),
// low by (pi^2/96)/N^2: 0.4 % at N = 5, 0.1 % at N = 10, 0.026 % at N = 20.
// For any frequency f of interest the relative error is about
// (2*pi*f*l/(N*c))^2/24, so N must grow in proportion to f: N >= 3.2*f/f1
// for 1 % (N >= 10*f/f1 for 0.1 %) -- e.g. a 10 m steel line (c ~ 1300 m/s,
// f1 ~ 33 Hz) studied up to 300 Hz needs N ~ 30 for 1 %.  The friction is
// the steady (quasi-static) one; frequency-dependent friction (Zielke) is
// not modelled, so the damping of the higher modes is underestimated.
use "ports.nut";
use "liquids.nut";
use "hydraulics.nut";

/// One segment of a line: Line (R, L) from the left port to the segment's
/// volume, whose pressure is the right port's:
///   der(p) = (Q - Q2)/((beta(p) + 1/Ewall)*fv*Vs),  Vs = pi*d^2/4*ls.
/// fv scales the volume (the last segment of a DistributedLine: 1/2).
class LineSegment super HydFourPort {
  param ls = 1 "segment length [m]; generic placeholder, set per instance";
  param d = 10e-3 "inner diameter [m]; generic placeholder, set per instance";
  param lambda = 0.04 "friction factor of the turbulent part [-]; PHYSICS.md (0: laminar only)";
  param zeta = 0 "local loss coefficient [-]; 0: none inside a line";
  param Ewall = 1e15 "wall modulus [Pa]: dV/V = dp/Ewall; steel tube ~ t*E_steel/d (2e11*1.5/10 = 3e10 for a 10 x 1.5 tube), hose 1e8-1e9";
  param fv = 1 "volume fraction of the segment [-]; 1 (1/2 for a chain's last segment)";
  param p0 = 0 "start pressure [Pa]; start value";
  param Q0 = 0 "start flow [m3/s]; start value";
  var oil: Liquid;
  var r: Line(oil = oil, l = ls, d = d, lambda = lambda, zeta = zeta, Q0 = Q0) "resistance and inertance";
  var p = p0 "pressure of the segment's volume [Pa]";
  rel r.left = left;
  rel r.p2 = p;
  rel p2 = p;
  rel der(p) = (r.Q - Q2)/((oil.beta(p) + 1/Ewall)*fv*pi*d^2/4*ls);
}

/// Lumped line: one segment (resistance, inertance, capacitance), the whole
/// volume at the right end.  Closed at the right with the pressure set at
/// the left, it rings at 1/(2*pi*sqrt(L*C)), L = 4*rho*l/(pi*d^2),
/// C = V/Ee = pi*d^2*l/(4*Ee): c/(2*pi*l), 36 % below the pipe's c/(4*l).
class LumpedLine super LineSegment {
  param l = 1 "length [m]; generic placeholder, set per instance";
  param ls = l "segment length [m]; the whole line";
}

/// Line with distributed parameters: N segments of length l/N (N >= 2),
/// the last one with half a volume (see the file's header: the resonance
/// f1*(4N/pi)*sin(pi/(4N)) of a closed end, and how N must grow with the
/// frequency of interest).  The left end's half cell (pi*d^2/4*l/(2N)) is
/// not in the line: it belongs to the volume that sets the pressure there.
/// pL: pressure at the right end; seg[i].p along the line at x = i*l/N.
class DistributedLine super HydFourPort {
  param N = 10 "number of segments [-]; >= 2, see the header for the frequency it resolves";
  param l = 10 "length [m]; generic placeholder, set per instance";
  param d = 10e-3 "inner diameter [m]; generic placeholder, set per instance";
  param lambda = 0.04 "friction factor of the turbulent part [-]; PHYSICS.md (0: laminar only)";
  param Ewall = 1e15 "wall modulus [Pa]; as LineSegment";
  param p0 = 0 "start pressure of the whole line [Pa]; start value";
  var oil: Liquid;
  var seg[N - 1]: LineSegment(oil = oil, ls = l/N, d = d, lambda = lambda, Ewall = Ewall, p0 = p0) "the first N - 1 segments";
  var last: LineSegment(oil = oil, ls = l/N, d = d, lambda = lambda, Ewall = Ewall, p0 = p0, fv = 0.5) "the last segment, half a volume";
  rel seg[1].left = left;
  for i in 1 .. N - 2 { rel seg[i].right = seg[i + 1].left; }
  rel seg[N - 1].right = last.left;
  rel last.right = right;
}
