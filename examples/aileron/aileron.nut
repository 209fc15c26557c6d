// aileron.nut -- the electro-hydraulic position control system (EHPCS) of an
// airplane aileron, after Grossschmidt & Pahapill (the seed paper), built
// from the knowledge base in classes/.  Subsystems as in the paper's sec. 6:
//   fbet  input device, position feedback, flight control computer, torque motor
//   nfsp  nozzle-and-flapper valve and servo valve spool
//   rs    servo valve slit resistors RS1...RS4 in pairs with tees (RS13, RS24)
//   cyl   cylinder without piston: body on its fixing with backlash
//   pis   piston with rod, piston orifice Q5, seal friction, rod elasticity
//   vel, ver  volume elastances of the left and right cylinder chambers
//   cm    crank mechanism with the aileron
// composed into Ehpcs, whose external variables are the paper's
// fi, om, T, Uin, Iin, pp, pt, Qp, Qt (Table 1).  Every task of Table 1 runs
// on the same classes: the planner orients the equations.
// Parameters: class AileronParams, the one place holding the numbers with
// their sources (docs/aileron.md has them in one table, with hand estimates).
use "ports.nut";
use "liquids.nut";
use "mechanics.nut";
use "hydraulics.nut";
use "electrics.nut";

/// The parameter set of the aileron EHPCS.  Sources: PHYSICS.md ("P"), the
/// seed paper ("paper"), derived from other parameters ("derived"), or a
/// design choice explained in docs/aileron.md ("choice").
class AileronParams {
  param pi = 3.141592653589793 [-] "[-]";
  // supply
  param ps = 21e6 [Pa] "supply pressure [Pa]; P: 21 MPa (3000 psi)";
  param pr = 0.3e6 [Pa] "return pressure [Pa]; P: 0.3-0.6 MPa";
  param pm0 = 0.5*(ps + pr) [Pa] "start pressure of chambers [Pa]; derived";
  // servo valve, main stage (Moog 30 class, P)
  param d = 4.15e-3 [m] "spool diameter [m]; P: end area 1.35e-5 m2";
  param wport = 9.33e-3 [m] "port width [m]; P: 9.33 mm";
  param k = wport/(pi*d) [-] "slit length coefficient [-]; P: port width 9.33 mm";
  param cr = 6e-6 [m] "radial clearance [m]; P";
  param re = 1e-6 [m] "edge rounding radius [m]; P";
  param Cd = 0.62 [-] "discharge coefficient [-]; sharp edge";
  param z1 = -3e-6 [m] "initial width of slit RS1, P->A [m]; choice: 3 um overlap";
  param z2 = -3e-6 [m] "initial width of slit RS2, P->B [m]; choice";
  param z3 = -3e-6 [m] "initial width of slit RS3, A->T [m]; choice";
  param z4 = -3e-6 [m] "initial width of slit RS4, B->T [m]; choice";
  param ms = 5e-3 [kg] "spool mass [kg]; P";
  param As = 1.35e-5 [m2] "spool end area [m2]; P";
  param bs = 0.5 [N*s/m] "spool viscous damping [N*s/m]; derived: mu*pi*d*20mm/cr";
  // pilot stage
  param DN = 0.4e-3 [m] "nozzle diameter [m]; choice (class typical 0.3-0.5 mm)";
  param xf0 = 50.7e-6 [m] "nozzle-flapper gap at null [m]; P 'nozzle 50.7 um'";
  param Cdf = 0.6 [-] "nozzle discharge coefficient [-]; choice";
  param Cdo = 0.8 [-] "inlet orifice discharge coefficient [-]; choice";
  param Vc = 1e-7 [m3] "spool end chamber volume [m3]; choice";
  // torque motor (electromechanical transducer)
  param Kt = 6.0 [N*m/A] "torque constant [N*m/A]; derived: rated 8 mA -> spool ~0.6 mm";
  param Km = 8 [N*m/rad] "magnetic spring [N*m/rad]; choice";
  param Kat = 16 [N*m/rad] "armature pivot stiffness [N*m/rad]; choice (net 8 N*m/rad)";
  param Ja = 2e-7 [kg*m2] "armature inertia [kg*m2]; choice (~1 kHz)";
  param Ba = 1.2e-3 [N*m*s/rad] "armature damping [N*m*s/rad]; choice (zeta ~0.4)";
  param rf = 8.5e-3 [m] "armature pivot to nozzle axis [m]; choice";
  param bf = 15e-3 [m] "nozzle axis to feedback spring ball [m]; choice";
  param Kw = 3000 [N/m] "feedback spring stiffness [N/m]; choice (valve ~85 Hz)";
  param hmax = 30.5e-6 [m] "flapper travel to the stops [m]; P";
  param Rc = 1000 [Ohm] "coil resistance [Ohm]; choice (8 V at 8 mA)";
  param Lc = 0.5 [H] "coil inductance [H]; choice (L/R = 0.5 ms)";
  param Irated = 8e-3 [A] "rated current [A]; P";
  // flight control computer and sensor
  param Rin = 10e3 [Ohm] "FCC input resistance [Ohm]; choice";
  param Ks = 100 [V/m] "position sensor gain [V/m]; choice (+-6 V over +-60 mm)";
  param Kf = 1.0 [A/m] "position loop gain [A/m]; choice: Kv ~ 12 1/s (docs/aileron.md)";
  param Ka = Kf*Rc/Ks [V/V] "FCC amplifier gain [V/V]; derived";
  param Usat = Rc*Irated [V] "FCC output saturation [V]; derived: rated current";
  param sdp = 3e-9 [m/Pa] "pressure feedback as sensor travel [m/Pa]; choice: 3 mm/MPa";
  param Kdp = Ks*sdp [V/Pa] "dynamic pressure feedback gain [V/Pa]; choice: 3 mm/MPa";
  param tdp = 0.2 [s] "pressure feedback high-pass time constant [s]; choice";
  param Kdv = 0 [V*s/m] "rate feedback gain [V*s/m]; choice: off";
  param wf = 310 [rad/s] "sensor filter natural frequency [rad/s]; P";
  param zf = 0.5 [-] "sensor filter damping [-]; P";
  // cylinder
  param A1 = 5.71e-3 [m2] "active area, chamber 1 [m2]; P: bore 97.65 mm, rod 47.57 mm";
  param A2 = 5.71e-3 [m2] "active area, chamber 2 [m2]; P (through rod)";
  param stroke = 0.12 [m] "stroke [m]; P: +-60 mm";
  param Vdead = 0.17*A1*stroke [m3] "dead volume per chamber [m3]; P: 17 % of swept";
  param V10 = Vdead + A1*stroke/2 [m3] "chamber 1 volume at mid stroke [m3]; derived";
  param V20 = Vdead + A2*stroke/2 [m3] "chamber 2 volume at mid stroke [m3]; derived";
  param Ewall = 5e-3*2.1e11/0.09765 [Pa] "wall modulus [Pa]; derived: 5 mm steel tube, t*E/D";
  param mpi = 8 [kg] "mass of piston and rod [kg]; choice (steel rod 0.5 m)";
  param cv = 1.7e4 [N*s/m] "viscous friction [N*s/m]; P";
  param Fcp = 200 [N] "piston seal Coulomb friction at p = 0 [N]; choice";
  param kpp = 2e-5 [m2] "piston seal pressure coefficient [m2]; choice";
  param Fcr = 150 [N] "rod seal Coulomb friction at p = 0 [N]; choice";
  param kpr = 1e-5 [m2] "rod seal pressure coefficient [m2]; choice";
  param vbrk = 0.025 [m/s] "seal breakaway velocity [m/s]; choice: RK4 at dt = 1e-5 needs (Fc/(vbrk/10))/m_red < 2.8/dt (docs/aileron.md)";
  param d5 = 0.1e-3 [m] "piston orifice diameter (Q5) [m]; choice";
  param mcy = 12 [kg] "cylinder body mass [kg]; choice";
  param kfix = 1.25e7 [N/m] "fixing (mount) stiffness [N/m]; P";
  param bfix = 5e-5 [m] "fixing backlash [m]; choice";
  param zeta = 0.02 [-] "structural damping ratio [-]; P: 2 % of critical";
  param meq = I/r^2 [kg] "aileron inertia reflected to the rod [kg]; derived";
  param dfix = 2*zeta*sqrt(kfix*meq) [N*s/m] "fixing damping [N*s/m]; derived";
  param kr = 1.87e7 [N/m] "rod + linkage stiffness [N/m]; P";
  param dr = 2*zeta*sqrt(kr*meq) [N*s/m] "rod damping [N*s/m]; derived";
  // crank mechanism and aileron
  param r = 0.155 [m] "crank radius (lever arm) [m]; P";
  param L0 = 0.45 [m] "actuator length at mid stroke [m]; choice";
  param Ic = 1.0 [kg*m2] "crank inertia [kg*m2]; choice";
  param I = 177 [kg*m2] "aileron inertia about the hinge [kg*m2]; P";
  param ca = 5e6 [N*m/rad] "aileron torsional stiffness [N*m/rad]; choice";
  param da = 2*zeta*sqrt(ca*I) [N*m*s/rad] "aileron torsional damping [N*m*s/rad]; derived";
  param bl = 1e-4 [rad] "crank mechanism backlash [rad]; choice";
  param ma = 60 [kg] "aileron mass [kg]; choice";
  param rcg = 0.05 [m] "c.g. behind the hinge [m]; choice (mass balanced)";
  param Tfc = 20 [N*m] "hinge bearing Coulomb friction [N*m]; choice";
  param Tfbrk = 30 [N*m] "hinge bearing breakaway friction [N*m]; choice";
  param Tfv = 50 [N*m*s/rad] "hinge bearing viscous friction [N*m*s/rad]; choice";
  param q = 10e3 [Pa] "dynamic pressure [Pa]; choice (~128 m/s, sea level)";
  param S = 2.5 [m2] "aileron area [m2]; choice";
  param c = 0.5 [m] "aileron chord [m]; choice";
  param Cha = -0.25 [1/rad] "hinge moment slope in alpha [1/rad]; choice";
  param Chd = -0.55 [1/rad] "hinge moment slope in delta [1/rad]; choice";
  param alpha = 0.05 [rad] "angle of attack [rad]; choice";
}

/// A 35 MPa variant (PHYSICS.md: 35 MPa systems): `on Ehpcs(par: AileronParams35)`.
class AileronParams35 super AileronParams {
  param ps = 35e6 [Pa] "supply pressure [Pa]; P: 35 MPa (5000 psi)";
}

/// fbet: input device, position feedback, flight control computer and
/// electromechanical transducer (the paper's Table 2; inputs Uin, xs, vr,
/// pressures, zsp, Fhd; outputs h, Iin, fie, ome).  xs is the stroke that the
/// sensor (an LVDT in the actuator) measures: rod relative to cylinder body.
class Fbet super Element {
  var par: AileronParams;
  var fcc: FlightControlComputer(Rin = par.Rin, Ka = par.Ka, Usat = par.Usat, Kdp = par.Kdp, tdp = par.tdp, Kdv = par.Kdv);
  var sen: PositionSensor(Ks = par.Ks, wf = par.wf, zf = par.zf);
  var tm: TorqueMotor(Kt = par.Kt, Km = par.Km, Kat = par.Kat, Ja = par.Ja, Ba = par.Ba, r = par.rf, b = par.bf, Kw = par.Kw, hmax = par.hmax, Rc = par.Rc, Lc = par.Lc);
  var Uin [V] "control input voltage [V]", Iin [A] "control input current [A]";
  var xs [m] "measured stroke [m]", vr [m/s] "rod velocity [m/s]";
  var p1ch [Pa] "pressure, chamber 1 [Pa]", p2ch [Pa] "pressure, chamber 2 [Pa]";
  var zsp [m] "spool shift [m]", Fhd [N] "jet force on the flapper [N]", Fw [N] "feedback spring force [N]";
  var h [m] "flapper shift [m]", fie [rad] "armature angle [rad]", ome [rad/s] "armature angular velocity [rad/s]";
  var Ie [A] "torque motor current [A]", Ue [V] "torque motor voltage [V]";
  rel fcc.Uin = Uin;
  rel fcc.Iin = Iin;
  rel sen.x = xs;
  rel fcc.Uf = sen.Uf;
  rel fcc.pL = p1ch - p2ch;
  rel fcc.vr = vr;
  rel tm.Ue = fcc.Ue;
  rel Ue = fcc.Ue;
  rel tm.zsp = zsp;
  rel tm.Fhd = Fhd;
  rel Fw = tm.Fw;
  rel h = tm.h;
  rel fie = tm.fie;
  rel ome = tm.ome;
  rel Ie = tm.Ie;
}

/// nfsp: nozzle-and-flapper valve and servo valve spool (the paper's Table 3;
/// inputs h, p1 (feeding), p10 (exit), Fz; outputs zsp, Q1nf, Q8nf, Fhd).
class Nfsp super Element {
  var par: AileronParams;
  var oil: Liquid;
  var nfv: NozzleFlapperValve(oil = oil, DN = par.DN, xf0 = par.xf0, Cdf = par.Cdf, Cdo = par.Cdo, As = par.As, Vc = par.Vc, p0 = par.pm0);
  var sp: Spool(ms = par.ms, As = par.As, bs = par.bs);
  var h [m] "flapper shift [m]", p1 [Pa] "feeding pressure [Pa]", p10 [Pa] "exit pressure [Pa]";
  var Q1nf [m3/s] "flow entering the pilot stage [m3/s]", Q8nf [m3/s] "flow leaving the pilot stage [m3/s]";
  var Fz [N] "flow force of the main stage on the spool [N]", Fw [N] "feedback spring force [N]";
  var zsp [m] "spool shift [m]", Fhd [N] "jet force on the flapper [N]";
  rel nfv.p1 = p1;
  rel nfv.Q1 = Q1nf;
  rel nfv.p2 = p10;
  rel nfv.Q2 = Q8nf;
  rel nfv.h = h;
  rel nfv.z = sp.z;
  rel nfv.vz = sp.v;
  rel sp.pa = nfv.pa;
  rel sp.pb = nfv.pb;
  rel sp.Fz = Fz;
  rel sp.Fw = Fw;
  rel zsp = sp.z;
  rel Fhd = nfv.Fhd;
}

/// rs: servo valve slit resistors in pairs with tees (the paper's Tables 4-8):
/// RS13 = RS1 (P->A, opens for z > 0) + RS3 (A->T), RS24 = RS2 (P->B) + RS4
/// (B->T, opens for z > 0).  Q1ch: flow into chamber 1; Q2ch: flow out of
/// chamber 2 (the cylinder's four-port convention); Fz = Fz13 + Fz24.
class Rs super Element {
  var par: AileronParams;
  var oil: Liquid;
  var rs13: SlitPair(oil = oil, d = par.d, k = par.k, cr = par.cr, re = par.re, Cd = par.Cd, zs0 = par.z1, dirs = 1, zr0 = par.z3, dirr = -1);
  var rs24: SlitPair(oil = oil, d = par.d, k = par.k, cr = par.cr, re = par.re, Cd = par.Cd, zs0 = par.z2, dirs = -1, zr0 = par.z4, dirr = 1);
  var zsp [m] "spool shift [m]", pp [Pa] "feeding pressure [Pa]", pt [Pa] "exit pressure [Pa]";
  var Qp [m3/s] "feeding flow of the main stage [m3/s]", Qt [m3/s] "exit flow of the main stage [m3/s]";
  var p1ch [Pa] "pressure, chamber 1 [Pa]", Q1ch [m3/s] "flow into chamber 1 [m3/s]";
  var p2ch [Pa] "pressure, chamber 2 [Pa]", Q2ch [m3/s] "flow out of chamber 2 [m3/s]";
  var Fz [N] "flow force on the spool, +z [N]";
  rel rs13.p1 = pp;
  rel rs24.p1 = pp;
  rel Qp = rs13.Q1 + rs24.Q1;
  rel rs13.p2 = pt;
  rel rs24.p2 = pt;
  rel Qt = rs13.Q2 + rs24.Q2;
  rel rs13.pc = p1ch;
  rel rs13.Qc = Q1ch;
  rel rs24.pc = p2ch;
  rel rs24.Qc = -Q2ch;
  rel rs13.z = zsp;
  rel rs24.z = zsp;
  rel Fz = rs13.Fz + rs24.Fz;
}

/// cyl: cylinder without piston (the paper's CY: fixing FI with backlash BL;
/// flange, bush and lid deformation are in the chambers' wall modulus).
class Cyl super CylinderFixing {
  var par: AileronParams;
  param mcy = par.mcy;
  param kfix = par.kfix;
  param bfix = par.bfix;
  param dfix = par.dfix;
}

/// pis: piston with rod, flow through the piston Q5, sealing friction and rod
/// deformation (the paper's Table 9).  Inputs: chamber pressures, rod end
/// position xr and velocity vr (from cm), body position/velocity (from cyl);
/// outputs: Fr (rod force on the crank), Fb (force on the body), the piston
/// position relative to the body xrel and velocity vrel, Q1pf, Q2pf.
/// The piston orifice q5 is a four-port between the two chambers.
class Pis super Element {
  var par: AileronParams;
  var oil: Liquid;
  var pi_: Piston(A1 = par.A1, A2 = par.A2, mpi = par.mpi, cv = par.cv, Fcp = par.Fcp, kpp = par.kpp, Fcr = par.Fcr, kpr = par.kpr, vbrk = par.vbrk) "piston PI with rod R";
  var q5: SharpOrifice(oil = oil, d = par.d5) "flow through the piston Q5";
  var rod: RodElasticity(c = par.kr, d = par.dr) "rod elasticity er";
  var p1ch [Pa] "pressure, chamber 1 [Pa]", p2ch [Pa] "pressure, chamber 2 [Pa]";
  var xr [m] "rod end displacement [m]", vr [m/s] "rod end velocity [m/s]", Fr [N] "rod force on the crank [N]";
  var xcy [m] "body displacement [m]", vcy [m/s] "body velocity [m/s]", Fb [N] "force on the body [N]";
  var xpi [m] "piston displacement [m]", vpi [m/s] "piston velocity [m/s]";
  var xrel [m] "piston relative to the body [m]", vrel [m/s] "its velocity [m/s]";
  var Q1pf [m3/s] "flow absorbed at chamber 1 by the piston [m3/s]", Q2pf [m3/s] "flow expelled from chamber 2 [m3/s]";
  var Q5 [m3/s] "flow through the piston [m3/s]", Ffpi [N] "piston seal friction [N]", Ffr [N] "rod seal friction [N]";
  rel pi_.p1ch = p1ch;
  rel pi_.p2ch = p2ch;
  rel pi_.vcy = vcy;
  rel vpi = pi_.vpi;
  rel rod.v1 = vpi;
  rel rod.v2 = vr;
  rel pi_.Fpir = rod.F1;
  rel Fr = rod.F2;
  rel xpi = xr + rod.dx;
  rel xrel = xpi - xcy;
  rel vrel = pi_.vrel;
  rel Fb = pi_.Fb;
  rel Q1pf = pi_.Q1pf;
  rel Q2pf = pi_.Q2pf;
  rel q5.p1 = p1ch;
  rel q5.p2 = p2ch;
  rel Q5 = q5.Q;
  rel Ffpi = pi_.Ffpi;
  rel Ffr = pi_.Ffr;
}

/// vel: volume elastance of the left cylinder chamber (the paper's velZDyn):
/// volume V10 + A1*xrel.
class Vel super Chamber {
  var par: AileronParams;
  param V0 = par.V10;
  param Aw = par.A1;
  param sgn = 1;
  param Ewall = par.Ewall;
  param p0 = par.pm0;
}

/// ver: volume elastance of the right cylinder chamber (verZDyn):
/// volume V20 - A2*xrel.
class Ver super Chamber {
  var par: AileronParams;
  param V0 = par.V20;
  param Aw = par.A2;
  param sgn = -1;
  param Ewall = par.Ewall;
  param p0 = par.pm0;
}

/// cm: crank mechanism with the aileron (the paper's Fig. 13-14, Table 11):
/// crank kinematics kxr, kvr, kFr of the crank angle fic, crank inertia,
/// aileron torsion elasticity with the mechanism backlash, surface inertia,
/// hinge torque Tp, dead weight Tm, bearing friction Tf.
/// Inputs Fr and T (or fi / om); outputs xr, vr, fi, om, fic.
class Cm super Element {
  var par: AileronParams;
  var cr: Crank(r = par.r, L0 = par.L0);
  var ci: Inertia(J = par.Ic) "crank inertia";
  var ail: Aileron(I = par.I, ca = par.ca, da = par.da, bl = par.bl, ma = par.ma, rcg = par.rcg, Tfc = par.Tfc, Tfbrk = par.Tfbrk, Tfv = par.Tfv, aero.q = par.q, aero.S = par.S, aero.c = par.c, aero.Cha = par.Cha, aero.Chd = par.Chd, aero.alpha = par.alpha);
  var Fr [N] "rod force [N]", xr [m] "rod end displacement [m]", vr [m/s] "rod end velocity [m/s]";
  var T [N*m] "torque delivered to an external load [N*m]", fi [rad] "aileron angle [rad]", om [rad/s] "aileron angular velocity [rad/s]";
  var fic [rad] "crank angle [rad]", omc [rad/s] "crank angular velocity [rad/s]";
  rel cr.Fr = Fr;
  rel cr.xr = xr;
  rel cr.vr = vr;
  rel cr.right = ci.left;
  rel ci.right = ail.left;
  rel cr.fic = ail.fic;
  rel fic = ail.fic;
  rel omc = ci.om;
  rel ail.T = T;
  rel fi = ail.fi;
  rel om = ail.om;
}

/// The aileron EHPCS: the subsystems connected as in the paper's Fig. 16.
/// External variables (Table 1): fi, om, T, Uin, Iin, pp, pt, Qp, Qt.
/// The liquid is one shared component: every element evaluates it at its own
/// pressure; a task may pick another (`on Ehpcs(oil: Skydrol)`).
class Ehpcs super Element {
  var par: AileronParams;
  var oil: MIL5606(T = 40) "aviation fluid at 40 degC (P: oil at 40 degC)";
  var fbet: Fbet(par = par);
  var nfsp: Nfsp(par = par, oil = oil);
  var rs: Rs(par = par, oil = oil);
  var cyl: Cyl(par = par);
  var pis: Pis(par = par, oil = oil);
  var vel: Vel(par = par, oil = oil);
  var ver: Ver(par = par, oil = oil);
  var cm: Cm(par = par);
  var fi [rad] "aileron position angle [rad]", om [rad/s] "aileron angular velocity [rad/s]";
  var T [N*m] "aileron shaft torque delivered to the load [N*m]";
  var Uin [V] "control input voltage [V]", Iin [A] "control input current [A]";
  var pp [Pa] "feeding pressure [Pa]", pt [Pa] "exit pressure [Pa]";
  var Qp [m3/s] "feeding flow [m3/s]", Qt [m3/s] "exit flow [m3/s]";
  var p1ch [Pa] "pressure, chamber 1 [Pa]", p2ch [Pa] "pressure, chamber 2 [Pa]";
  var Q1ch [m3/s] "flow into chamber 1 [m3/s]", Q2ch [m3/s] "flow out of chamber 2 [m3/s]";
  var xs [m] "actuator stroke (piston relative to body) [m]", zsp [m] "spool shift [m]";
  // supply and return
  rel rs.pp = pp;
  rel rs.pt = pt;
  rel nfsp.p1 = pp;
  rel nfsp.p10 = pt;
  rel Qp = rs.Qp + nfsp.Q1nf;
  rel Qt = rs.Qt + nfsp.Q8nf;
  // valve -- chambers -- piston orifice (a four-port chain)
  rel rs.p1ch = p1ch;
  rel rs.Q1ch = Q1ch;
  rel rs.p2ch = p2ch;
  rel rs.Q2ch = Q2ch;
  rel vel.p1 = p1ch;
  rel vel.Q1 = Q1ch;
  rel vel.right = pis.q5.left;
  rel pis.q5.right = ver.left;
  rel ver.p2 = p2ch;
  rel ver.Q2 = Q2ch;
  rel vel.xw = pis.xrel;
  rel vel.vw = pis.vrel;
  rel ver.xw = pis.xrel;
  rel ver.vw = pis.vrel;
  rel pis.p1ch = p1ch;
  rel pis.p2ch = p2ch;
  // mechanics: piston -- crank -- aileron, body -- fixing
  rel pis.xr = cm.xr;
  rel pis.vr = cm.vr;
  rel cm.Fr = pis.Fr;
  rel pis.xcy = cyl.xcy;
  rel pis.vcy = cyl.vcy;
  rel cyl.Fb = pis.Fb;
  rel cm.T = T;
  rel fi = cm.fi;
  rel om = cm.om;
  rel xs = pis.xrel;
  // servo valve: spool, flow force, pilot stage, torque motor
  rel rs.zsp = nfsp.zsp;
  rel zsp = nfsp.zsp;
  rel nfsp.Fz = rs.Fz;
  rel fbet.zsp = nfsp.zsp;
  rel nfsp.h = fbet.h;
  rel fbet.Fhd = nfsp.Fhd;
  rel nfsp.Fw = fbet.Fw;
  // flight control computer
  rel fbet.Uin = Uin;
  rel Iin = fbet.Iin;
  rel fbet.xs = pis.xrel;
  rel fbet.vr = cm.vr;
  rel fbet.p1ch = p1ch;
  rel fbet.p2ch = p2ch;
}

// ----------------------------------------------------------------- tasks ----
// The five processes of the paper's Table 1 (plus characteristic curves).

/// Static: the aileron held at fi; torque needed, currents, flows.
task static_fi on Ehpcs {
  given fi = 0.02, Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt;
  static;
}

/// Static characteristic: holding torque against the aileron angle at Uin = 0
/// (servo stiffness, then the pressure limit +-(ps - pt)*A*r).
task static_sweep on Ehpcs {
  given fi = sweep(0.0025, 0.1, 40), Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt, p1ch, p2ch, zsp, xs;
  static;
}

/// Steady-state motion at om with the valve driven open (Uin = 2 V puts the
/// current at its 8 mA limit): torque, current, flows.
task steady_om on Ehpcs {
  given om = 0.01, Uin = 2, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt;
  steady;
}

/// Steady characteristic: load torque against aileron rate at full valve
/// opening (the drive's torque-speed curve).
task steady_sweep on Ehpcs {
  given om = sweep(0.01, 0.4, 40), Uin = 2, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt, p1ch, p2ch, zsp;
  steady;
}

/// Transient response of the aileron position angle to a 1 V command step
/// (10 mm stroke, fi ~ 0.064 rad).
task step_fi on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  find fi, Iin, Qp, Qt;
  transient(t1 = 0.5, dt = 1e-5, method = rk4, start = static);
  output "step_fi.csv";
  plot fi, Iin, Qp, Qt;
}

/// Transient response of the aileron angular velocity to the same step.
task step_om on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  find om, Iin, Qp, Qt;
  transient(t1 = 0.5, dt = 1e-5, method = rk4, start = static);
  output "step_om.csv";
  plot om, Iin, Qp, Qt;
}

/// Transient response of the aileron torque: the surface is driven with a
/// given angular velocity (2 Hz, 0.02 rad/s amplitude, fi amplitude 1.6 mrad)
/// while the servo holds Uin = 0.  Uses der(om) of the given signal.  From
/// the static start: the servo at rest at t = 0 (fi, driven by the given
/// om, keeps its start value 0).
task torque_om on Ehpcs {
  given om = sine(0.02, 2, 0, 0), Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt;
  transient(t1 = 0.5, dt = 1e-5, method = rk4, start = static);
  output "torque_om.csv";
  plot T, Iin, Qp, Qt;
}

// The torque transient with the angle given, fi(t), is in torque_fi.nut: it
// needs der(om) with om = der(fi), the second derivative of the given signal.

/// The same with the angle given, fi(t) = 1.6 mrad * sin(2 pi 2 t): der(fi) = om
/// makes om the signal's derivative, and der(om) its second derivative.
task torque_fi on Ehpcs {
  given fi = sine(1.5915e-3, 2, 0, 0), Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt;
  transient(t1 = 0.5, dt = 1e-5, method = rk4, start = static);
  output "torque_fi.csv";
  plot T, Iin, Qp, Qt;
}
