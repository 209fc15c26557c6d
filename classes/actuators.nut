// actuators.nut -- hydraulic cylinders (one element each, with end stops)
// and the gas-charged accumulator.  Pressures gauge [Pa], flows [m3/s].
//
// A cylinder here is massless: its rod port (F, v) carries the force the
// rod exerts on the load and the rod's velocity, and the piston's mass is
// lumped with the load (a Mass of mechanics.nut at the rod port, m = piston
// + load).  So the cylinder and its load never both hold the same velocity
// as a state.  The chambers are compressible (the liquid's E at the chamber
// pressure, dead volumes included); the end stops are stiff smooth springs
// with damping in contact.
use "ports.nut";
use "liquids.nut";
use "smooth.nut";

/// Double-acting cylinder (differential, single rod): bore D, rod d, stroke
/// s, piston position x (0: retracted, s: extended).  Chamber A (piston
/// side, left port: flow QA enters) and chamber B (rod side, right port:
/// flow QB leaves), internal leakage Cip across the piston:
///   VA = VA0 + AA*x,  VB = VB0 + AB*(s - x),  AA = pi*D^2/4,  AB = pi*(D^2 - d^2)/4
///   der(pA) = E(pA)/VA*(QA - AA*v - Cip*(pA - pB))
///   der(pB) = E(pB)/VB*(AB*v + Cip*(pA - pB) - QB)
///   F = AA*pA - AB*pB - bv*v - Fst,   der(x) = v
///   Fst = kst*(sp(x - s, ex) - sp(-x, ex)) + dst*v*(sstep(x - s, ex) + sstep(-x, ex))
/// F is the force on the load at the rod port (F, v).  The end stops are
/// springs of stiffness kst (the contact damping dst can pull a little as
/// the piston leaves a stop; away from a stop its smoothing leaves a tail
/// kst*ex^2/(4*distance), 2.5e-4 N*m over the distance: 0.0025 N at 0.1 m).  Steady motion (v given, der(p) = 0): QA =
/// AA*v + leakage; static (v = 0): F = AA*pA - AB*pB.  The hydraulic natural
/// frequency with a load mass m: sqrt(E/m*(AA^2/VA + AB^2/VB)).
/// At rest with its valve closed it has no rest position in mid-stroke: the
/// closed edges' and the piston's leakage let a load creep (2000 kg on a
/// 63/36 mm cylinder behind DirectionalValve43's default Aleak: ~20 um/s
/// down), so a static or linear task finds no point there; on a stop it has
/// one (both chambers near half the supply behind a closed centre's equal
/// leaks; start pA0, pB0 and x0 near it: tests/e2e/newcomer.sh).
/// Forms (tests/e2e/library.sh): YD/ in steady motion (pressures and
/// velocity given: flows and force); in a circuit the chambers' pressures
/// are states (out at both ports).
class Cylinder super Element, Smooth {
  param D = 50e-3 "bore [m]; generic placeholder (ISO 3320 series: 25, 32, 40, 50, 63, 80, 100 mm), set per instance";
  param d = 28e-3 "rod diameter [m]; generic placeholder (ISO 3320: 28 mm for a 50 mm bore, area ratio ~1.46)";
  param s = 0.2 "stroke [m]; generic placeholder, set per instance";
  param AA = pi*D^2/4 "piston area [m2]; derived";
  param AB = pi*(D^2 - d^2)/4 "annulus area [m2]; derived";
  param VA0 = 0.05*AA*s + 2e-5 "dead volume of chamber A, hose to the valve included [m3]; assumption: 5 % of the swept volume + 20 cm3";
  param VB0 = 0.05*AB*s + 2e-5 "dead volume of chamber B [m3]; as VA0";
  param Cip = 1e-14 "internal leakage coefficient [m3/(s*Pa)]; assumption: 0.6 cm3/min at 1 MPa (good seals)";
  param bv = 1000 "viscous friction [N*s/m]; assumption";
  param kst = 1e9 "end stop stiffness [N/m]; assumption (a steel stop, ~1 um per kN)";
  param dst = 1e5 "end stop damping in contact [N*s/m]; assumption";
  param ex = 1e-6 "smoothing of the stop contact [m]; regularisation";
  param x0 = 0 "start position [m]; start value, set per task";
  param pA0 = 0 "start pressure in chamber A [Pa]; start value";
  param pB0 = 0 "start pressure in chamber B [Pa]; start value";
  var oil: Liquid;
  var pA = pA0 "pressure, chamber A [Pa]", QA "flow entering chamber A [m3/s]";
  var pB = pB0 "pressure, chamber B [Pa]", QB "flow leaving chamber B [m3/s]";
  var F "force of the rod on the load [N]", v "rod velocity, extending [m/s]";
  var x = x0 "piston position [m]", Fst "end stop force [N]";
  alias left = (pA, QA) "chamber A, piston side";
  alias right = (pB, QB) "chamber B, rod side";
  alias rod = (F, v) "rod: force on the load, velocity";
  rel der(x) = v;
  rel der(pA) = (QA - AA*v - Cip*(pA - pB))/(oil.beta(pA)*(VA0 + AA*x));
  rel der(pB) = (AB*v + Cip*(pA - pB) - QB)/(oil.beta(pB)*(VB0 + AB*(s - x)));
  rel Fst = kst*(sp(x - s, ex) - sp(-x, ex)) + dst*v*(sstep(x - s, ex) + sstep(-x, ex));
  rel F = AA*pA - AB*pB - bv*v - Fst;
}

/// Single-acting cylinder (plunger or spring return): chamber A only (the
/// left port), a return spring of rate ks preloaded with Fs0 at x = 0, end
/// stops as Cylinder:
///   der(pA) = E(pA)/VA*(QA - AA*v),  F = AA*pA - Fs0 - ks*x - bv*v - Fst.
class SingleActingCylinder super Element, Smooth {
  param D = 40e-3 "bore (plunger diameter) [m]; generic placeholder, set per instance";
  param s = 0.1 "stroke [m]; generic placeholder, set per instance";
  param AA = pi*D^2/4 "piston area [m2]; derived";
  param VA0 = 0.05*AA*s + 2e-5 "dead volume [m3]; assumption, as Cylinder";
  param ks = 2e3 "return spring rate [N/m]; assumption";
  param Fs0 = 200 "return spring preload at x = 0 [N]; assumption";
  param bv = 500 "viscous friction [N*s/m]; assumption";
  param kst = 1e9 "end stop stiffness [N/m]; as Cylinder";
  param dst = 1e5 "end stop damping [N*s/m]; as Cylinder";
  param ex = 1e-6 "smoothing of the stop contact [m]; regularisation";
  param x0 = 0 "start position [m]; start value";
  param pA0 = 0 "start pressure [Pa]; start value";
  var oil: Liquid;
  var pA = pA0 "chamber pressure [Pa]", QA "flow entering the chamber [m3/s]";
  var F "force of the rod on the load [N]", v "rod velocity, extending [m/s]";
  var x = x0 "position [m]", Fst "end stop force [N]";
  alias left = (pA, QA) "chamber";
  alias rod = (F, v) "rod: force on the load, velocity";
  rel der(x) = v;
  rel der(pA) = (QA - AA*v)/(oil.beta(pA)*(VA0 + AA*x));
  rel Fst = kst*(sp(x - s, ex) - sp(-x, ex)) + dst*v*(sstep(x - s, ex) + sstep(-x, ex));
  rel F = AA*pA - Fs0 - ks*x - bv*v - Fst;
}

/// Gas-charged (bladder or piston) accumulator: gas volume V0 at the
/// pre-charge pressure p0 (gauge), polytropic exponent n (1: slow,
/// isothermal; 1.4: fast, adiabatic for nitrogen at low pressure).  The oil
/// volume Vo is the state; the flow Q1 enters at the port:
///   der(Vo) = Q1,   p1 = (p0 + pa)*(V0/(V0 - Vo))^n - pa      (Vo >= 0)
/// (pa: the atmosphere, the gas law is in absolute pressure).  Below the
/// pre-charge (Vo < 0, the bladder at the poppet) the port pressure falls
/// steeply as a stiff spring of rate p0/(Ve) [Pa/m3], joined smoothly
/// (sp over eV): the accumulator cannot give more oil than it holds.
/// The oil's own compressibility and the gas's heat exchange are not
/// modelled.  Start: Vo0 from a start pressure pst by the same law.
class Accumulator super HydTwoPort, Smooth {
  param V0 = 1e-3 "gas volume at pre-charge (nominal size) [m3]; generic placeholder (1 L), set per instance";
  param p0 = 9e6 "gas pre-charge pressure, gauge [Pa]; generic placeholder: 0.9 of the lowest working pressure (accumulator makers' rule)";
  param n = 1.4 "polytropic exponent [-]; 1 isothermal (slow) ... 1.4 adiabatic (fast)";
  param pa = 1.01325e5 "atmospheric pressure [Pa]; ISO 2533 standard atmosphere";
  param eV = 1e-5*V0 "smoothing of the empty corner [m3]; regularisation (1e-5 of V0: the stiff branch adds p0*eV^2/(4*Ve*Vo) above it, 1e-7 of p0 at Vo = V0/4)";
  param Ve = 1e-3*V0 "volume over which the empty accumulator's pressure falls by p0 [m3]; regularisation";
  param pst = p0 "start pressure [Pa]; start value (p0: empty)";
  param Vo0 = V0*(1 - ((p0 + pa)/(max(pst, p0) + pa))^(1/n)) "start oil volume [m3]; derived from pst";
  var Vo = Vo0 "oil volume [m3]", pg "gas pressure, gauge [Pa]";
  rel der(Vo) = Q1;
  rel pg = (p0 + pa)*(V0/(V0 - sp(Vo, eV)))^n - pa;
  rel p1 = (p0 + pa)*(V0/(V0 - sp(Vo, eV)))^n - pa + p0/Ve*(Vo - sp(Vo, eV));
}

/// Double-acting cylinder with end-of-stroke cushioning at both ends: a
/// Cylinder whose ports pass a throttle each.  In the last lc of the stroke
/// a spear closes the free port (area Af, over the length dl) and the oil
/// leaving the chamber must pass the cushion throttle Ac, so the pressure
/// in the leaving chamber rises and brakes the piston; a check valve
/// (area Acv, cracking at pck) lets the oil in freely when the piston
/// starts back.  At port A (left; cushioning the retraction, x -> 0):
///   fA  = sclamp((x - lc + dl)/dl, e)              (1: free, 0: the spear in)
///   QA  = q(pA - cyl.pA, Ac + Af*fA + Acv*sclamp((pA - cyl.pA - pck)/dpck, e), rho)
/// and likewise at port B with s - x (cushioning the extension, x -> s):
///   QB  = q(cyl.pB - pB, Ac + Af*fB + Acv*sclamp((pB - cyl.pB - pck)/dpck, e), rho).
/// Extending at v in the cushion against the force F0 on the rod, the
/// brake pressure is the throttle's drop, AB*pB = AA*pA - bv*v - F0 with
/// AB*v = Cd*Ac*sqrt(2*pB/rho) (tests/e2e/library2.sh: the two plateaus of
/// the speed, free and cushioned).  In a circuit its form is YD/ (the port
/// pressures given, the flows out) with the Cylinder inside ZD/.
class CushionedCylinder super Element, EdgeLaw {
  param D = 50e-3 [m] "bore [m]; generic placeholder, set per instance";
  param d = 28e-3 [m] "rod diameter [m]; generic placeholder, set per instance";
  param s = 0.2 [m] "stroke [m]; generic placeholder, set per instance";
  param lc = 20e-3 [m] "cushion length at each end [m]; assumption (ISO 6020/2 cylinders: 15-30 mm)";
  param dl = 1e-3 [m] "length over which the spear closes the free port [m]; assumption";
  param dport = 6e-3 [m] "port diameter [m]; generic placeholder";
  param Af = pi*dport^2/4 [m2] "free port area [m2]; derived";
  param dc = 1e-3 [m] "cushion throttle diameter [m]; assumption (an adjusting screw's opening)";
  param Ac = pi*dc^2/4 [m2] "cushion throttle area [m2]; derived";
  param Acv = Af "area of the open check valve [m2]; the port's";
  param pck = 0.1e6 [Pa] "check valve's cracking pressure [Pa]; assumption";
  param dpck = 0.2e6 [Pa] "check valve's opening band [Pa]; assumption";
  param bv = 1000 [N*s/m] "viscous friction [N*s/m]; assumption";
  param x0 = 0 [m] "start position [m]; start value";
  param pA0 = 0 [Pa] "start pressure in chamber A [Pa]; start value";
  param pB0 = 0 [Pa] "start pressure in chamber B [Pa]; start value";
  param e = 0.02 [-] "corner smoothing, fraction of a length or band [-]; regularisation";
  var oil: Liquid;
  var cyl: Cylinder(oil = oil, D = D, d = d, s = s, bv = bv, x0 = x0, pA0 = pA0, pB0 = pB0) "the cylinder behind the throttles";
  var pA [Pa] "pressure at port A [Pa]", QA [m3/s] "flow entering at port A [m3/s]";
  var pB [Pa] "pressure at port B [Pa]", QB [m3/s] "flow leaving at port B [m3/s]";
  var F [N] "force of the rod on the load [N]", v [m/s] "rod velocity, extending [m/s]";
  var fA [-] "port A's free opening (1: free, 0: cushioning) [-]", fB [-] "port B's [-]";
  alias left = (pA, QA) "port A, piston side";
  alias right = (pB, QB) "port B, rod side";
  alias rod = (F, v) "rod: force on the load, velocity";
  rel cyl.rod = rod;
  rel fA = sclamp((cyl.x - lc + dl)/dl, e);
  rel fB = sclamp((s - cyl.x - lc + dl)/dl, e);
  rel QA = q(pA - cyl.pA, Ac + Af*fA + Acv*sclamp((pA - cyl.pA - pck)/dpck, e), oil.rho(0.5*(pA + cyl.pA)));
  rel cyl.QA = QA;
  rel QB = q(cyl.pB - pB, Ac + Af*fB + Acv*sclamp((pB - cyl.pB - pck)/dpck, e), oil.rho(0.5*(pB + cyl.pB)));
  rel cyl.QB = QB;
}
