// mechanics.nut -- translational and rotational elements.
//
// Compliances are written with a DEFLECTION state (der(dx) = v1 - v2), not
// with the positions of both ends: then `static` gives v1 = v2 = 0 and the
// deflection from the force, and `steady` gives v1 = v2 (both ends move
// together) with the deflection from the force -- the same equations serve
// static, steady-state motion and transients.  Positions are carried by
// explicit position variables where an element needs them (crank, chambers).
use "ports.nut";

// ---------------------------------------------------------------- laws ----

/// Smooth Stribeck friction law (PHYSICS.md):
///   F(v) = sqrt(2e)*(Fbrk - Fc)*exp(-(v/vSt)^2)*v/vSt + Fc*tanh(v/vCoul) + f*v,
///   vSt = vbrk*sqrt(2), vCoul = vbrk/10.
/// F(0) = 0 and F is smooth: no stick state, so Newton and explicit integrators
/// accept it; the peak |F| = Fbrk is reached near |v| = vbrk.  Also used for
/// torques (F [N*m], v [rad/s], f [N*m*s/rad]).
class StribeckLaw {
  param vbrk = 0.01 "breakaway velocity [m/s] (or [rad/s]); generic placeholder, set per instance";
  param f = 0 "viscous coefficient [N*s/m] (or [N*m*s/rad]); 0: none unless set";
  param vSt = vbrk*sqrt(2) "Stribeck velocity [m/s]; PHYSICS.md: vbrk*sqrt(2)";
  param vCoul = vbrk/10 "Coulomb velocity threshold [m/s]; PHYSICS.md: vbrk/10";
  fun F(v, Fc, Fbrk) = sqrt(2*exp(1))*(Fbrk - Fc)*exp(-(v/vSt)^2)*v/vSt + Fc*tanh(v/vCoul) + f*v;
  // The same law from its two shapes of v, for elements whose several
  // frictions share one v and one law (Piston): the exp and the tanh once.
  fun sSt(v) = sqrt(2*exp(1))*exp(-(v/vSt)^2)*v/vSt;
  fun sC(v) = tanh(v/vCoul);
  fun Fs(s1, s2, v, Fc, Fbrk) = (Fbrk - Fc)*s1 + Fc*s2 + f*v;
}

/// Backlash with elastic contact (PHYSICS.md): total play b (gap b/2 on each
/// side), contact stiffness c, contact damping d.  Smooth dead zone
///   dz(x) = x + (sqrt((x - b/2)^2 + eps^2) - sqrt((x + b/2)^2 + eps^2))/2
/// (x - b/2 beyond the right contact, x + b/2 beyond the left, 0 inside),
/// contact indicator w(x) = dz'(x) in [0, 1].  The contact force
///   Fc = c*dz(x) + d*w(x)*v   is limited so that contact never pulls
/// (if dz > 0 then max(Fc, 0) else min(Fc, 0)); cgap*x is a weak stiffness
/// inside the play, so that a static force always has exactly one deflection
/// (Newton never meets a zero slope).
class BacklashLaw {
  param b = 1e-4 "total play [m] (or [rad]); generic placeholder, set per instance";
  param c = 1e7 "contact stiffness [N/m] (or [N*m/rad]); generic placeholder, set per instance";
  param d = 0 "contact damping [N*s/m] (or [N*m*s/rad]); 0: none unless set";
  param cgap = 1e-2*c "stiffness inside the play [N/m]; regularisation";
  param eps = 0.1*b "smoothing of the contact corners [m]; regularisation, b/10";
  fun dz(x) = x + 0.5*(sqrt((x - 0.5*b)^2 + eps^2) - sqrt((x + 0.5*b)^2 + eps^2));
  fun w(x) = 1 + 0.5*((x - 0.5*b)/sqrt((x - 0.5*b)^2 + eps^2) - (x + 0.5*b)/sqrt((x + 0.5*b)^2 + eps^2));
  fun Fcon(x, v) = c*dz(x) + d*w(x)*v;
  fun F(x, v) = cgap*x + (if dz(x) > 0 then max(Fcon(x, v), 0) else min(Fcon(x, v), 0));
}

// ------------------------------------------------------- translational ----

/// Mass: m*der(v) = F1 - F2; both ports move with v.
class Mass super TransFourPort {
  param m = 1 [kg] "mass [kg]; generic placeholder, set per instance";
  var v = 0 [m/s] "velocity [m/s]";
  rel m*der(v) = F1 - F2;
  rel v1 = v;
  rel v2 = v;
}

/// Linear spring, deflection state dx (compression for v1 > v2).
class Spring super TransFourPort {
  param c = 1e6 [N/m] "stiffness [N/m]; generic placeholder, set per instance";
  var dx = 0 [m] "deflection [m]";
  rel der(dx) = v1 - v2;
  rel F1 = c*dx;
  rel F2 = F1;
}

/// Linear damper.
class Damper super TransFourPort {
  param d = 1e3 [N*s/m] "damping [N*s/m]; generic placeholder, set per instance";
  rel F1 = d*(v1 - v2);
  rel F2 = F1;
}

/// Spring and damper in parallel (Kelvin-Voigt), deflection state dx.
class SpringDamper super TransFourPort {
  param c = 1e6 [N/m] "stiffness [N/m]; generic placeholder, set per instance";
  param d = 0 [N*s/m] "damping [N*s/m]; 0: none unless set";
  var dx = 0 [m] "deflection [m]";
  rel der(dx) = v1 - v2;
  rel F1 = c*dx + d*(v1 - v2);
  rel F2 = F1;
}

/// Smooth Stribeck friction between the two ports (relative velocity v1 - v2).
class Friction super TransFourPort {
  param Fc = 100 [N] "Coulomb force [N]; generic placeholder, set per instance";
  param Fbrk = 1.3*Fc [N] "breakaway force [N]; typical 1.2-1.5 Fc (assumption)";
  param vbrk = 0.01 [m/s] "breakaway velocity [m/s]; generic placeholder, set per instance";
  param f = 0 [N*s/m] "viscous coefficient [N*s/m]; 0: none unless set";
  var law: StribeckLaw(vbrk = vbrk, f = f);
  rel F1 = law.F(v1 - v2, Fc, Fbrk);
  rel F2 = F1;
}

/// Backlash with elastic contact between the two ports, deflection state dx.
class Backlash super TransFourPort {
  param b = 1e-4 [m] "total play [m]; generic placeholder, set per instance";
  param c = 1e7 [N/m] "contact stiffness [N/m]; generic placeholder, set per instance";
  param d = 0 [N*s/m] "contact damping [N*s/m]; 0: none unless set";
  var law: BacklashLaw(b = b, c = c, d = d);
  var dx = 0 [m] "relative displacement [m]";
  rel der(dx) = v1 - v2;
  rel F1 = law.F(dx, v1 - v2);
  rel F2 = F1;
}

// ---------------------------------------------------------- rotational ----

/// Rotational inertia: J*der(om) = T1 - T2.
class Inertia super RotFourPort {
  param J = 1 [kg*m2] "moment of inertia [kg*m2]; generic placeholder, set per instance";
  var om = 0 [rad/s] "angular velocity [rad/s]";
  rel J*der(om) = T1 - T2;
  rel om1 = om;
  rel om2 = om;
}

/// Torsion spring and damper, twist state dfi.
class TorsionSpring super RotFourPort {
  param c = 1e5 [N*m/rad] "torsional stiffness [N*m/rad]; generic placeholder, set per instance";
  param d = 0 [N*m*s/rad] "torsional damping [N*m*s/rad]; 0: none unless set";
  var dfi = 0 [rad] "twist [rad]";
  rel der(dfi) = om1 - om2;
  rel T1 = c*dfi + d*(om1 - om2);
  rel T2 = T1;
}

/// Rotational damper.
class RotDamper super RotFourPort {
  param d = 1 [N*m*s/rad] "damping [N*m*s/rad]; generic placeholder, set per instance";
  rel T1 = d*(om1 - om2);
  rel T2 = T1;
}

/// Smooth Stribeck friction torque (relative angular velocity om1 - om2).
class RotFriction super RotFourPort {
  param Tc = 10 [N*m] "Coulomb torque [N*m]; generic placeholder, set per instance";
  param Tbrk = 1.3*Tc [N*m] "breakaway torque [N*m]; typical 1.2-1.5 Tc (assumption)";
  param ombrk = 0.01 [rad/s] "breakaway angular velocity [rad/s]; generic placeholder, set per instance";
  param f = 0 [N*m*s/rad] "viscous coefficient [N*m*s/rad]; 0: none unless set";
  var law: StribeckLaw(vbrk = ombrk, f = f);
  rel T1 = law.F(om1 - om2, Tc, Tbrk);
  rel T2 = T1;
}

/// Torsion elasticity with backlash (elastic contact): the play b in series
/// with the torsional stiffness c; twist state fibl.
class RotBacklash super RotFourPort {
  param b = 1e-4 [rad] "total angular play [rad]; generic placeholder, set per instance";
  param c = 1e6 [N*m/rad] "torsional stiffness in contact [N*m/rad]; generic placeholder, set per instance";
  param d = 0 [N*m*s/rad] "torsional damping in contact [N*m*s/rad]; 0: none unless set";
  var law: BacklashLaw(b = b, c = c, d = d);
  var fibl = 0 [rad] "twist including the play [rad]";
  rel der(fibl) = om1 - om2;
  rel T1 = law.F(fibl, om1 - om2);
  rel T2 = T1;
}

// ------------------------------------------------ crank and aileron ----

/// Crank mechanism (the paper's Fig. 13): a crank of radius r on the aileron
/// shaft, its pin driven by an actuator whose far eye is fixed at distance L0
/// (mid stroke: actuator perpendicular to the crank, fic = 0, xr = 0).
/// Kinematics, with the pin at (r*sin fic, r*cos fic) and the eye at (-L0, r):
///   l(fic) = sqrt((L0 + r*sin fic)^2 + (r*cos fic - r)^2),  xr = kxr(fic) = l - L0,
///   kvr(fic) = dl/dfic = r*(L0*cos fic + r*sin fic)/l      (vr = kvr*omc),
///   kFr(fic) = kvr(fic)  (virtual work; friction is a separate element).
/// Left port (Fr, vr): translational, rod side; right port (TFr, omc): shaft.
class Crank super Element {
  param r = 0.155 [m] "crank radius (lever arm) [m]; PHYSICS.md lever arm";
  param L0 = 0.45 [m] "actuator eye-to-pin length at mid stroke [m]; aileron choice (docs/aileron.md)";
  var Fr [N] "rod force on the crank pin, along the actuator [N]", vr [m/s] "rod end velocity [m/s]";
  var TFr [N*m] "crank torque from the rod force [N*m]", omc [rad/s] "crank angular velocity [rad/s]";
  var fic [rad] "crank angle [rad]", xr [m] "rod end displacement [m]";
  alias left = (Fr, vr) "translational port (rod)";
  alias right = (TFr, omc) "rotational port (shaft)";
  fun l(f) = sqrt((L0 + r*sin(f))^2 + (r*cos(f) - r)^2);
  fun kxr(f) = l(f) - L0;
  fun kvr(f) = r*(L0*cos(f) + r*sin(f))/l(f);
  fun kFr(f) = kvr(f);
  rel xr = kxr(fic);
  rel vr = kvr(fic)*omc;
  rel TFr = kFr(fic)*Fr;
}

/// Aerodynamic hinge torque coefficients and flight condition.  Sign
/// convention: fi > 0 trailing edge down; a positive torque turns the surface
/// trailing edge down.  Tp = q*S*c*(Ch0 + Cha*alpha + Chd*fi).
class HingeAero {
  param q = 10e3 [Pa] "dynamic pressure [Pa]; ~128 m/s at sea level";
  param S = 2.5 [m2] "aileron area [m2]; assumption (large transport outboard aileron)";
  param c = 0.5 [m] "aileron mean chord aft of the hinge [m]; assumption";
  param Ch0 = 0 [-] "hinge moment coefficient at zero [-]; 0: symmetric section (assumption)";
  param Cha = -0.25 [1/rad] "dCh/dalpha [1/rad]; typical plain flap, aerodynamic balance";
  param Chd = -0.55 [1/rad] "dCh/ddelta [1/rad]; typical plain flap, aerodynamic balance";
  param alpha = 0.05 [rad] "wing angle of attack at the aileron [rad]; assumption (cruise, ~3 deg)";
  fun Tp(fi) = q*S*c*(Ch0 + Cha*alpha + Chd*fi);
}

/// Aileron: surface inertia I on its hinge, driven through torsion elasticity
/// with backlash (twist fit, the crank/shaft side at left) and loaded by the
/// aerodynamic hinge torque Tp(fi), the dead-weight torque Tm(fi) and the
/// bearing friction Tf(om).  T is the torque the surface delivers to an
/// external load (T > 0 resists fi > 0).  Ta = total shaft torque except
/// inertia and damping (the paper's Ta).
///   I*der(om) = Tsh + Tp + Tm - Tf - T,   der(fi) = om,   fic = fi + fit.
class Aileron super Element {
  param I = 177 [kg*m2] "moment of inertia of surface and crank about the hinge [kg*m2]; PHYSICS.md";
  param ca = 5e6 [N*m/rad] "torsional stiffness between crank and surface [N*m/rad]; assumption (torque tube)";
  param da = 0 [N*m*s/rad] "torsional damping [N*m*s/rad]; 0 unless set (the aileron model: 2 % of critical, PHYSICS.md)";
  param bl = 1e-4 [rad] "crank mechanism backlash (total) [rad]; aileron choice (docs/aileron.md)";
  param ma = 60 [kg] "surface mass [kg]; assumption";
  param rcg = 0.05 [m] "centre of gravity behind the hinge [m]; assumption (mass balanced)";
  param fim = 0 [rad] "wing dihedral/attitude angle added in the dead weight [rad]; 0: level wing";
  param Tfc = 20 [N*m] "bearing Coulomb friction [N*m]; assumption";
  param Tfbrk = 30 [N*m] "bearing breakaway friction [N*m]; assumption";
  param ombrk = 0.01 [rad/s] "breakaway angular velocity [rad/s]; assumption";
  param Tfv = 50 [N*m*s/rad] "bearing viscous friction [N*m*s/rad]; assumption";
  var aero: HingeAero;
  var tor: RotBacklash(b = bl, c = ca, d = da);
  var fr: StribeckLaw(vbrk = ombrk, f = Tfv);
  var fi = 0 [rad] "aileron position angle [rad]", om = 0 [rad/s] "aileron angular velocity [rad/s]";
  var fic [rad] "crank angle [rad]", omc [rad/s] "crank angular velocity [rad/s]";
  var Tsh [N*m] "shaft torque from the crank through the torsion [N*m]", T [N*m] "torque delivered to an external load [N*m]";
  var Tp [N*m] "aerodynamic hinge torque [N*m]", Tm [N*m] "dead-weight torque [N*m]", Tf [N*m] "bearing friction torque [N*m]";
  var Ta [N*m] "total torque except inertia and damping [N*m]";
  alias left = (Tsh, omc) "crank side";
  alias right = (T, om) "external load";
  rel tor.left = left;
  rel tor.om2 = om;
  rel fic = fi + tor.fibl;
  rel Tp = aero.Tp(fi);
  rel Tm = ma*g*rcg*cos(fi + fim);
  rel Tf = fr.F(om, Tfc, Tfbrk);
  rel Ta = tor.T2 + Tp + Tm;
  rel I*der(om) = Ta - Tf - T;
  rel der(fi) = om;
}
