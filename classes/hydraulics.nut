// hydraulics.nut -- hydraulic functional elements (FEs).
//
// Every element is written once, as equations; the planner gives it the
// multi-port form (Y, Z, G, H, ...) the task needs.  Pressures are gauge [Pa],
// flows [m3/s].  Liquid properties are evaluated at the element's own mean
// pressure through the shared liquid component `oil`.
// Regularisation (PHYSICS.md): orifices are smooth through dp = 0 (finite
// slope, laminar below a critical Reynolds number), so Newton never meets an
// infinite derivative.
use "ports.nut";
use "liquids.nut";
use "mechanics.nut";

// ------------------------------------------------------------ orifices ----

/// Turbulent orifice law, regularised through dp = 0 (PHYSICS.md):
///   Q = Cd*A*sqrt(2/rho)*dp/(dp^2 + pcr^2)^(1/4),  dp = p1 - p2,
/// equal to Cd*A*sqrt(2|dp|/rho)*sign(dp) for |dp| >> pcr and laminar
/// (Q proportional to dp) below; pcr is the drop at the critical Reynolds
/// number Re_cr, Re = 4Q/(pi*dh*nu): pcr = rho/2*(Re_cr*nu*pi*dh/(4*Cd*A))^2.
/// Each subclass states Q = q(p1, p2, area, hydraulic diameter) with the
/// area written out (not through the variables A, dh, which are outputs):
/// an equation with fewer auxiliary unknowns leaves the planner no
/// ill-conditioned inversion (e.g. the law solved for dh) to choose.
class OrificeLaw super HydFourPort {
  param Cd = 0.62 [-] "discharge coefficient [-]; sharp edge, turbulent";
  param Re_cr = 10 [-] "critical Reynolds number [-]; Merritt: sharp-edged orifices are turbulent above ~10";
  var oil: Liquid;
  var A [m2] "flow area [m2]", dh [m] "hydraulic diameter [m]", Q [m3/s] "flow [m3/s]";
  var rho [kg/m3] "density at the mean pressure [kg/m3]", pcr [Pa] "laminar/turbulent transition pressure drop [Pa]";
  fun rhom(pa, pb) = oil.rho(0.5*(pa + pb));
  fun pcrit(pa, pb, Af, df) = 0.5*rhom(pa, pb)*(Re_cr*oil.nu(0.5*(pa + pb))*pi*df/(4*Cd*Af))^2;
  fun q(pa, pb, Af, df) = Cd*Af*sqrt(2/rhom(pa, pb))*(pa - pb)/((pa - pb)^2 + pcrit(pa, pb, Af, df)^2)^0.25;
  rel Q1 = Q;
  rel Q2 = Q;
  rel rho = rhom(p1, p2);
  rel pcr = pcrit(p1, p2, A, dh);
}

/// Variable orifice: flow area A is an input variable (kept >= Amin smoothly).
class VariableOrifice super OrificeLaw {
  param Amin = 1e-14 [m2] "smallest area [m2]; keeps pcr finite";
  var Av [m2] "commanded area [m2]";
  fun Ae(a) = sqrt(a^2 + Amin^2);
  rel Q = q(p1, p2, Ae(Av), sqrt(4*Ae(Av)/pi));
  rel A = Ae(Av);
  rel dh = sqrt(4*A/pi);
}

/// Sharp-edged orifice of diameter d.
class SharpOrifice super OrificeLaw {
  param d = 1e-3 [m] "orifice diameter [m]; generic placeholder, set per instance";
  rel Q = q(p1, p2, pi*d^2/4, d);
  rel A = pi*d^2/4;
  rel dh = d;
}

/// Laminar resistance (capillary, Hagen-Poiseuille): Q = (p1 - p2)/RL,
/// RL = 128*mu*l/(pi*d^4) with mu at the mean pressure.
class LaminarResistance super HydFourPort {
  param l = 0.01 [m] "length [m]; generic placeholder (a 10 mm capillary), set per instance";
  param d = 0.5e-3 [m] "diameter [m]; generic placeholder, set per instance";
  var oil: Liquid;
  var Q [m3/s] "flow [m3/s]", RL [Pa*s/m3] "laminar resistance [Pa*s/m3]";
  fun rl(pa, pb) = 128*oil.mu(0.5*(pa + pb))*l/(pi*d^4);
  rel p1 - p2 = rl(p1, p2)*Q;
  rel RL = rl(p1, p2);
  rel Q1 = Q;
  rel Q2 = Q;
}

// ----------------------------------------------------- lines, junctions ----

/// Line (pipe, hose) with laminar and turbulent resistance and inertance
/// (PHYSICS.md):  p1 - p2 = RL*Q + RT*Q*|Q| + L*der(Q),
///   RL = 2*75*l*nu*rho/(pi*d^4),  RT = 8*rho*(zeta + lambda*l/d)/(pi^2*d^4),
///   L = 4*rho*l/(pi*d^2).
/// Incompressible: add an Elastance for the line's capacity.
class Line super HydFourPort {
  param l = 1 [m] "length [m]; generic placeholder, set per instance";
  param d = 8e-3 [m] "inner diameter [m]; generic placeholder (8 mm: a 10 x 1 tube), set per instance";
  param zeta = 1.5 [-] "local loss coefficient (inlet + outlet) [-]; sharp inlet 0.5 + outlet 1.0 (Idelchik)";
  param lambda = 0.04 [-] "friction factor [-]; PHYSICS.md";
  param Q0 = 0 [m3/s] "start flow [m3/s]; start value, set per task";
  var oil: Liquid;
  var Q = Q0 [m3/s] "flow [m3/s]", rho [kg/m3] "density [kg/m3]", RL [Pa*s/m3] "[Pa*s/m3]", RT [Pa*s2/m6] "[Pa*s2/m6]", L [kg/m4] "inertance [kg/m4]";
  fun rhom(pa, pb) = oil.rho(0.5*(pa + pb));
  fun rl(pa, pb) = 150*l*oil.nu(0.5*(pa + pb))*rhom(pa, pb)/(pi*d^4);
  fun rt(pa, pb) = 8*rhom(pa, pb)*(zeta + lambda*l/d)/(pi^2*d^4);
  fun li(pa, pb) = 4*rhom(pa, pb)*l/(pi*d^2);
  rel p1 - p2 = rl(p1, p2)*Q + rt(p1, p2)*Q*abs(Q) + li(p1, p2)*der(Q);
  rel rho = rhom(p1, p2);
  rel RL = rl(p1, p2);
  rel RT = rt(p1, p2);
  rel L = li(p1, p2);
  rel Q1 = Q;
  rel Q2 = Q;
}

/// Tee coupling IE: one pressure, Q1 enters at the left, Q2 leaves at the
/// right and Q3 leaves at the branch.
class Tee super HydFourPort {
  var p3 [Pa] "branch pressure [Pa]", Q3 [m3/s] "flow leaving at the branch [m3/s]";
  alias branch = (p3, Q3) "branch port";
  rel p2 = p1;
  rel p3 = p1;
  rel Q1 = Q2 + Q3;
}

// ------------------------------------------------------------ volumes ----

/// Volume elastance (fixed volume V): der(p) = E(p)/V*(Q1 - Q2).
class Elastance super HydFourPort {
  param V = 1e-4 [m3] "volume [m3]; generic placeholder, set per instance";
  param p0 = 0 [Pa] "start pressure [Pa]; start value, set per task";
  var oil: Liquid;
  var p = p0 [Pa] "pressure [Pa]";
  rel p1 = p;
  rel p2 = p;
  rel der(p) = oil.E(p)/V*(Q1 - Q2);
}

/// Volume elastance with a moving wall (spool end, piston): volume
/// V = V0 + sgn*Aw*xw, wall velocity vw, compliant walls (modulus Ewall):
///   der(p) = Ee(p)/V*(Q1 - Q2 - sgn*Aw*vw),  1/Ee = 1/E(p) + 1/Ewall
/// (written with the compressibility beta(p) = 1/E(p): one division).
/// sgn = +1 when xw > 0 enlarges the chamber.  The paper's velZ/verZ.
class Chamber super HydFourPort {
  param V0 = 1e-4 [m3] "volume at xw = 0 [m3], dead volume included; generic placeholder, set per instance";
  param Aw = 0 [m2] "area of the moving wall [m2]; 0: a fixed volume until set";
  param sgn = 1 "+1: xw > 0 enlarges the chamber; -1: shrinks it";
  param Ewall = 1e15 [Pa] "wall modulus [Pa]: dV/V = dp/Ewall; thin tube ~ t*E_steel/D";
  param Vmin = 0.02*V0 [m3] "smallest volume [m3]; guards a piston at its end stop";
  param p0 = 0 [Pa] "start pressure [Pa]; start value, set per task";
  var oil: Liquid;
  var p = p0 [Pa] "pressure [Pa]", V [m3] "volume [m3]", xw [m] "wall position [m]", vw [m/s] "wall velocity [m/s]";
  var Qw [m3/s] "flow displaced by the wall, leaving the liquid [m3/s]";
  rel p1 = p;
  rel p2 = p;
  rel V = max(V0 + sgn*Aw*xw, Vmin);
  rel Qw = sgn*Aw*vw;
  rel der(p) = (Q1 - Q2 - Qw)/((oil.beta(p) + 1/Ewall)*max(V0 + sgn*Aw*xw, Vmin));
}

// ---------------------------------------------------- servo valve slits ----

/// Servo valve slit resistor RS (the paper's sec. 6.3):
///   Q = K*FzQ(z, z0)*Fp(p1, p2),  K = Cd*pi*d*k*sqrt(2/rho),
/// written as one smooth law for overlapped and open slits.  Signed slit
/// width x = z0 + dir*z (z0 < 0: overlap).  Edge rounding re smooths the
/// corner: opening xo = (x + sqrt(x^2 + re^2))/2 (-> x when open, -> 0 when
/// overlapped), overlap length L = xo - x (-> |x| when overlapped, -> 0 when
/// open), metering gap a = sqrt(xo^2 + cr^2) (radial clearance cr: the gap
/// never closes; FzQ = a).  Pressure drop = orifice + annular leakage in series:
///   dp = RL*Q + RT*Q*|Q|,  RT = rho/(2*(Cd*w*a)^2),
///   RL = 12*mu*L/(w*cr^3*(1 + 1.5*ecc^2)) + RT*Qcr,  Qcr = Re_cr*w*nu/2,
/// solved explicitly: Q = 2*dp/(RL + sqrt(RL^2 + 4*RT*|dp|)).  Open (L -> 0)
/// it is K*a*sqrt(dp) (Fp = sqrt(dp)); overlapped it is the gap leakage
/// pi*R*cr^3/(6*mu*L)*(1 + 1.5*ecc^2)*dp (PHYSICS.md), joined continuously and
/// smoothly (C1 in z and dp).
/// Flow (Bernoulli) force on the spool, from the jet momentum, always closing:
///   Fz = -dir*rho*Q^2*cos(theta)/(Cc*w*a),  Cc = Cd/Cv
/// (= -dir*2*Cd*Cv*w*a*dp*cos(theta) for an open slit, ~0.43*w*x*dp).
class ServoSlit super HydFourPort {
  param d = 4.15e-3 [m] "spool diameter [m]; PHYSICS.md (end area 1.35e-5 m2)";
  param k = 0.716 [-] "slit length coefficient (fraction of the circumference) [-]; w = 9.33 mm, PHYSICS.md";
  param w = k*pi*d [m] "slit (port) width [m]; derived";
  param z0 = -3e-6 [m] "initial slit width [m]; overlap negative (the paper's z1...z4)";
  param dir = 1 "+1: the slit opens for z > 0; -1: it closes";
  param cr = 6e-6 [m] "radial clearance [m]; PHYSICS.md";
  param re = 1e-6 [m] "edge rounding radius [m]; PHYSICS.md";
  param ecc = 0 [-] "relative eccentricity of the spool [-]; 0: concentric, the smallest leakage (fully eccentric: 1, 2.5x)";
  param Cd = 0.62 [-] "discharge coefficient (the paper's mu) [-]; sharp-edged metering edge, Merritt (1967)";
  param Cv = 0.98 [-] "velocity coefficient [-]; Merritt (1967)";
  param theta = 69*pi/180 [rad] "jet angle [rad]; von Mises 69 deg";
  param Re_cr = 10 [-] "critical Reynolds number of the metering edge [-]; as OrificeLaw (Merritt: turbulent above ~10)";
  var oil: Liquid;
  var z [m] "spool shift [m]", x [m] "signed slit width [m]", xo [m] "slit opening [m]", L [m] "overlap length [m]";
  var a [m] "metering gap (FzQ) [m]", Q [m3/s] "flow from left to right [m3/s]", Fz [N] "flow force on the spool, +z [N]";
  var rho [kg/m3] "density [kg/m3]", RT [Pa*s2/m6] "turbulent resistance [Pa*s2/m6]", RL [Pa*s/m3] "laminar resistance [Pa*s/m3]";
  fun xf(zz) = z0 + dir*zz;
  fun xof(zz) = 0.5*(xf(zz) + sqrt(xf(zz)^2 + re^2));
  fun Lf(zz) = xof(zz) - xf(zz);
  fun af(zz) = sqrt(xof(zz)^2 + cr^2);
  fun rhom(pa, pb) = oil.rho(0.5*(pa + pb));
  fun rt(pa, pb, zz) = rhom(pa, pb)/(2*(Cd*w*af(zz))^2);
  fun rl(pa, pb, zz) = 12*oil.mu(0.5*(pa + pb))*Lf(zz)/(w*cr^3*(1 + 1.5*ecc^2)) + rt(pa, pb, zz)*Re_cr*w*oil.nu(0.5*(pa + pb))/2;
  fun q(pa, pb, zz) = 2*(pa - pb)/(rl(pa, pb, zz) + sqrt(rl(pa, pb, zz)^2 + 4*rt(pa, pb, zz)*abs(pa - pb)));
  rel Q = q(p1, p2, z);
  rel Q1 = Q;
  rel Q2 = Q;
  rel x = xf(z);
  rel xo = xof(z);
  rel L = Lf(z);
  rel a = af(z);
  rel rho = rhom(p1, p2);
  rel RT = rt(p1, p2, z);
  rel RL = rl(p1, p2, z);
  rel Fz = -dir*rhom(p1, p2)*Q^2*cos(theta)/(Cd/Cv*w*af(z));
}

/// Servo valve slit pair with tee coupling IE (the paper's RS13 / RS24,
/// Tables 5-6): supply slit from the left port (supply) to the tee, return
/// slit from the tee to the right port (return), the tee's branch goes to the
/// cylinder chamber.  Fz = summed flow force of both slits (Fz13, Fz24).
class SlitPair super HydFourPort {
  param d = 4.15e-3 [m] "spool diameter [m]; as ServoSlit (PHYSICS.md)";
  param k = 0.716 [-] "slit length coefficient [-]; as ServoSlit (PHYSICS.md)";
  param cr = 6e-6 [m] "radial clearance [m]; as ServoSlit (PHYSICS.md)";
  param re = 1e-6 [m] "edge rounding radius [m]; as ServoSlit (PHYSICS.md)";
  param Cd = 0.62 [-] "discharge coefficient [-]; as ServoSlit";
  param zs0 = -3e-6 [m] "initial width of the supply slit [m] (overlap negative); as ServoSlit: 3 um overlap, aileron choice";
  param dirs = 1 [-] "+1: the supply slit opens for z > 0 [-]; convention";
  param zr0 = -3e-6 [m] "initial width of the return slit [m] (overlap negative); as ServoSlit: 3 um overlap, aileron choice";
  param dirr = -1 [-] "+1: the return slit opens for z > 0 [-]; convention: -1, it closes as the supply slit opens";
  var oil: Liquid;
  var ss: ServoSlit(oil = oil, d = d, k = k, cr = cr, re = re, Cd = Cd, z0 = zs0, dir = dirs) "supply slit";
  var sr: ServoSlit(oil = oil, d = d, k = k, cr = cr, re = re, Cd = Cd, z0 = zr0, dir = dirr) "return slit";
  var ie: Tee "tee coupling IE to the chamber";
  var z [m] "spool shift [m]", Fz [N] "flow force of the pair on the spool, +z [N]";
  var pc [Pa] "chamber pressure [Pa]", Qc [m3/s] "flow from the valve into the chamber [m3/s]";
  alias branch = (pc, Qc) "chamber port";
  rel ss.left = left;
  rel ss.right = ie.left;
  rel ie.right = sr.left;
  rel sr.right = right;
  rel ie.branch = branch;
  rel ss.z = z;
  rel sr.z = z;
  rel Fz = ss.Fz + sr.Fz;
}

// ----------------------------------------------------- pilot stage ----

/// Nozzle-and-flapper resistance N: flow from the nozzle (left, back
/// pressure) through the curtain area pi*DN*xg to the flapper chamber
/// (right).  Gap xg = xf0 - dir*h, kept positive smoothly (eg) so that a
/// flapper touching the nozzle gives a tiny, not a negative, area.  Force of
/// the jet on the flapper in +h: Fh = -dir*AN*(p1 - p2), AN = pi*DN^2/4
/// (PHYSICS.md).  The curtain area stays below the bore area while xg < DN/4.
class NozzleFlapper super OrificeLaw {
  param DN = 0.4e-3 [m] "nozzle diameter [m]; assumption (Moog 30 class)";
  param xf0 = 50.7e-6 [m] "nozzle-flapper gap at null [m]; PHYSICS.md 'nozzle 50.7 um'";
  param dir = 1 [-] "+1: h > 0 closes this nozzle [-]; convention";
  param eg = 0.2e-6 [m] "smoothing of the gap near contact [m]; numerical, 0.4 % of the null gap";
  param AN = pi*DN^2/4 [m2] "nozzle area [m2]; derived";
  var h [m] "flapper shift from the centre [m]", xg [m] "nozzle-flapper gap [m]", Fh [N] "jet force on the flapper, +h [N]";
  fun xgf(hh) = 0.5*(xf0 - dir*hh + sqrt((xf0 - dir*hh)^2 + eg^2));
  rel Q = q(p1, p2, pi*DN*xgf(h), 2*xgf(h));
  rel xg = xgf(h);
  rel A = pi*DN*xg;
  rel dh = 2*xg;
  rel Fh = -dir*AN*(p1 - p2);
}

/// Nozzle-and-flapper valve (pilot stage, the paper's Fig. 5 without the
/// filter and drain resistances): from the supply (left port) through the
/// inlet orifices R_a, R_b into the spool-end chambers a, b and through the
/// nozzles N_a, N_b to the return (right port).  Chamber a is at the +z end
/// of the spool (z > 0 shrinks it), chamber b at the -z end; h > 0 closes
/// nozzle b, raises pb and drives the spool to +z.  Inputs: flapper shift h,
/// spool shift z and velocity vz; outputs: pa, pb, Fhd = AN*(pa - pb) (jet
/// force on the flapper, +h), supply flow Q1 and return flow Q2.
class NozzleFlapperValve super HydFourPort {
  param DN = 0.4e-3 [m] "nozzle diameter [m]; assumption";
  param xf0 = 50.7e-6 [m] "nozzle-flapper gap at null [m]; PHYSICS.md";
  param Cdf = 0.6 [-] "nozzle (curtain) discharge coefficient [-]; aileron choice (docs/aileron.md)";
  param Cdo = 0.8 [-] "inlet orifice discharge coefficient [-]; aileron choice: short tube (docs/aileron.md)";
  param d0 = sqrt(4*Cdf*DN*xf0/Cdo) [m] "inlet orifice diameter [m]; derived: null pressure = (supply + return)/2";
  param As = 1.35e-5 [m2] "spool end area [m2]; PHYSICS.md";
  param Vc = 1e-7 [m3] "spool end chamber volume at null [m3]; assumption";
  param p0 = 10.65e6 [Pa] "start pressure of the end chambers [Pa]; start value: (21 + 0.3)/2 MPa, PHYSICS.md supply and return";
  var oil: Liquid;
  var ora: SharpOrifice(oil = oil, d = d0, Cd = Cdo) "inlet orifice R_a";
  var orb: SharpOrifice(oil = oil, d = d0, Cd = Cdo) "inlet orifice R_b";
  var cha: Chamber(oil = oil, V0 = Vc, Aw = As, sgn = -1, p0 = p0) "spool end chamber a (+z end)";
  var chb: Chamber(oil = oil, V0 = Vc, Aw = As, sgn = 1, p0 = p0) "spool end chamber b (-z end)";
  var nza: NozzleFlapper(oil = oil, DN = DN, xf0 = xf0, Cd = Cdf, dir = -1) "nozzle N_a";
  var nzb: NozzleFlapper(oil = oil, DN = DN, xf0 = xf0, Cd = Cdf, dir = 1) "nozzle N_b";
  var h [m] "flapper shift [m]", z [m] "spool shift [m]", vz [m/s] "spool velocity [m/s]";
  var pa [Pa] "pressure in chamber a [Pa]", pb [Pa] "pressure in chamber b [Pa]", Fhd [N] "jet force on the flapper, +h [N]";
  // supply tee (IE1): both inlet orifices at the supply pressure
  rel ora.p1 = p1;
  rel orb.p1 = p1;
  rel Q1 = ora.Q1 + orb.Q1;
  rel ora.right = cha.left;
  rel cha.right = nza.left;
  rel orb.right = chb.left;
  rel chb.right = nzb.left;
  // return tee (IE4): both nozzles discharge to the return pressure
  rel nza.p2 = p2;
  rel nzb.p2 = p2;
  rel Q2 = nza.Q2 + nzb.Q2;
  rel cha.xw = z;
  rel chb.xw = z;
  rel cha.vw = vz;
  rel chb.vw = vz;
  rel nza.h = h;
  rel nzb.h = h;
  rel pa = cha.p;
  rel pb = chb.p;
  rel Fhd = nza.Fh + nzb.Fh;
}

/// Servo valve spool: mass ms driven by the end pressures, the flow force Fz
/// of the slits and the feedback spring force Fw (restoring, acts in -z),
/// viscous damping bs.  ms*der(v) = As*(pb - pa) + Fz - Fw - bs*v.
/// The stroke stops (+-1.25 mm, PHYSICS.md) are not modelled: with the
/// current saturation of the flight control computer the spool stays inside.
class Spool super Element {
  param ms = 5e-3 [kg] "spool mass [kg]; PHYSICS.md";
  param As = 1.35e-5 [m2] "end area [m2]; PHYSICS.md";
  param bs = 0.5 [N*s/m] "viscous damping [N*s/m]; annulus: mu*pi*d*l/cr";
  var z = 0 [m] "spool shift from hydraulic null (the paper's zsp) [m]", v = 0 [m/s] "spool velocity [m/s]";
  var pa [Pa] "pressure at the +z end [Pa]", pb [Pa] "pressure at the -z end [Pa]";
  var Fz [N] "flow force of the slits, +z [N]", Fw [N] "feedback spring force on the spool, acting in -z [N]";
  rel der(z) = v;
  rel ms*der(v) = As*(pb - pa) + Fz - Fw - bs*v;
}

// ------------------------------------------------------------ cylinder ----

/// Seal friction (O-ring, smooth Stribeck), Coulomb level growing with the
/// pressures it seals: Fc = Fc0 + kp*(pa+ + pb+), Fbrk = fbr*Fc.
class SealFriction super Element {
  param Fc0 = 100 [N] "Coulomb friction at zero pressure [N]; generic placeholder (an O-ring of ~50 mm), set per instance";
  param kp = 1e-5 [N/Pa] "pressure coefficient [N/Pa] (= m2); generic placeholder, set per instance";
  param fbr = 1.3 [-] "breakaway / Coulomb ratio [-]; typical elastomer seal 1.2-1.5 (assumption)";
  param vbrk = 5e-3 [m/s] "breakaway velocity [m/s]; typical 1-10 mm/s (assumption)";
  param f = 0 [N*s/m] "viscous coefficient [N*s/m]; 0: none unless set";
  var law: StribeckLaw(vbrk = vbrk, f = f);
  var v [m/s] "sliding velocity [m/s]", pa [Pa] "sealed pressure a [Pa]", pb [Pa] "sealed pressure b [Pa]";
  var Fc [N] "Coulomb level [N]", F [N] "friction force, opposing v [N]";
  rel Fc = Fc0 + kp*(max(pa, 0) + max(pb, 0));
  rel F = law.F(v, Fc, fbr*Fc);
}

/// Piston with rod (the paper's PI + R, through-rod cylinder): mass mpi,
/// active areas A1 (chamber 1) and A2 (chamber 2), piston seal friction Ffpi
/// (with the viscous friction cv), rod seal friction Ffr (two rod seals).
///   mpi*der(vpi) = A1*p1ch - A2*p2ch - Ffpi - Ffr - Fpir
/// Fpir: force from the piston to the rod; Fb: reaction on the cylinder body;
/// Q1pf, Q2pf: flows displaced by the piston (relative velocity vrel).
/// The three seals are SealFriction laws (Coulomb level growing with the
/// sealed pressures, Stribeck law of vrel): the piston seal between the
/// chambers, a rod seal at each chamber against the atmosphere.  They slide
/// at the same vrel with the same breakaway velocity, so they share one
/// StribeckLaw and its two shapes of vrel (sSt, sC): the same forces as
/// three SealFriction elements, with one exp and one tanh instead of three.
class Piston super Element {
  param A1 = 5.71e-3 [m2] "active area, chamber 1 [m2]; PHYSICS.md";
  param A2 = 5.71e-3 [m2] "active area, chamber 2 [m2]; PHYSICS.md";
  param mpi = 8 [kg] "mass of piston with rod [kg]; aileron choice: piston + 0.5 m steel rod (docs/aileron.md)";
  param cv = 1.7e4 [N*s/m] "viscous friction [N*s/m]; PHYSICS.md";
  param Fcp = 200 [N] "piston seal Coulomb friction at zero pressure [N]; aileron choice (docs/aileron.md)";
  param kpp = 2e-5 [m2] "piston seal pressure coefficient [m2]; aileron choice (docs/aileron.md)";
  param Fcr = 150 [N] "rod seal Coulomb friction at zero pressure [N]; aileron choice (docs/aileron.md)";
  param kpr = 1e-5 [m2] "rod seal pressure coefficient [m2]; aileron choice (docs/aileron.md)";
  param fbr = 1.3 [-] "breakaway / Coulomb ratio of the seals [-]; as SealFriction";
  param vbrk = 5e-3 [m/s] "breakaway velocity [m/s]; as SealFriction (the aileron model sets 0.025)";
  var law: StribeckLaw(vbrk = vbrk) "friction law of the three seals";
  var p1ch [Pa] "pressure, chamber 1 [Pa]", p2ch [Pa] "pressure, chamber 2 [Pa]";
  var vpi = 0 [m/s] "piston velocity [m/s]", vcy [m/s] "cylinder body velocity [m/s]", vrel [m/s] "piston velocity relative to the body [m/s]";
  var Fpir [N] "force from the piston to the rod [N]", Fb [N] "force on the cylinder body [N]";
  var Ffpi [N] "piston seal friction [N]", Ffr [N] "rod seal friction [N]";
  var Fcpi [N] "Coulomb level of the piston seal [N]", Fcr1 [N] "of the rod seal at chamber 1 [N]", Fcr2 [N] "of the rod seal at chamber 2 [N]";
  var sSt [-] "Stribeck shape of vrel [-]", sC [-] "Coulomb shape of vrel [-]";
  var Q1pf [m3/s] "flow absorbed by chamber 1's growth [m3/s]", Q2pf [m3/s] "flow expelled by chamber 2's shrinking [m3/s]";
  rel vrel = vpi - vcy;
  rel Fcpi = Fcp + kpp*(max(p1ch, 0) + max(p2ch, 0));
  rel Fcr1 = Fcr + kpr*max(p1ch, 0);
  rel Fcr2 = Fcr + kpr*max(p2ch, 0);
  rel sSt = law.sSt(vrel);
  rel sC = law.sC(vrel);
  rel Ffpi = law.Fs(sSt, sC, vrel, Fcpi, fbr*Fcpi) + cv*vrel;
  rel Ffr = law.Fs(sSt, sC, vrel, Fcr1 + Fcr2, fbr*(Fcr1 + Fcr2));
  rel mpi*der(vpi) = A1*p1ch - A2*p2ch - Ffpi - Ffr - Fpir;
  rel Fb = -A1*p1ch + A2*p2ch + Ffpi + Ffr;
  rel Q1pf = A1*vrel;
  rel Q2pf = A2*vrel;
}

/// Piston orifice Q5: a sharp orifice through the piston from chamber 1
/// (left port) to chamber 2 (right port), a deliberate leak that damps the
/// load resonance (the paper's piston with Q5).
class PistonOrifice super SharpOrifice {
  param d = 0.1e-3 [m] "orifice diameter [m]; aileron choice: ~0.05 L/min at 10 MPa (docs/aileron.md)";
}

/// Piston rod elasticity er (with the linkage up to the crank pin), spring
/// and damper; left = piston side, right = rod end.
class RodElasticity super SpringDamper {
  param c = 1.87e7 [N/m] "stiffness [N/m]; PHYSICS.md linkage stiffness";
  param d = 1.48e4 [N*s/m] "damping [N*s/m]; 2 % of critical with the reflected aileron inertia";
}

/// Cylinder without piston (the paper's CY: fixing FI with backlash BL,
/// flange, bush, lid): body mass mcy on an elastic fixing with play bfix.
/// Fb: force on the body from inside; Ffix: force into the fixing.
/// Flange and lid deformation are lumped into the chambers' wall modulus.
class CylinderFixing super Element {
  param mcy = 12 [kg] "mass of the cylinder body [kg]; assumption";
  param kfix = 1.25e7 [N/m] "fixing (mount) stiffness [N/m]; PHYSICS.md";
  param bfix = 5e-5 [m] "fixing backlash, total [m]; assumption (bearing play)";
  param dfix = 1.2e4 [N*s/m] "fixing damping [N*s/m]; 2 % of critical with the reflected aileron inertia";
  var law: BacklashLaw(b = bfix, c = kfix, d = dfix);
  var xcy = 0 [m] "body displacement [m]", vcy = 0 [m/s] "body velocity [m/s]";
  var Fb [N] "force on the body from inside [N]", Ffix [N] "force from the body into the fixing [N]";
  rel der(xcy) = vcy;
  rel mcy*der(vcy) = Fb - Ffix;
  rel Ffix = law.F(xcy, vcy);
}
