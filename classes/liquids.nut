// liquids.nut -- hydraulic liquids: bulk modulus E(p), density rho(p),
// kinematic viscosity nu(p) and dynamic viscosity mu(p) at pressure p
// (gauge [Pa]), temperature T [degC] and undissolved air content air.
//
// Model (the Grossschmidt-Harf style of the aileron paper, "Computing the
// statics and dynamics of airplane aileron position control using the NUT
// language"; parameter values in docs/aileron.md):
//   liquid compressibility  beta_f = 1/(Af*p + Bf)
//   air compressibility     beta_a = (air/kappa)/(p + 1e5) * 1e5/(p + 1e5),
//                           p clamped at -0.9e5 (near vacuum)
//   beta = beta_f + beta_a, E = 1/beta            (compressibility, effective bulk modulus)
//   rho = rho15/(1 + alfa*(T - 15)) * (1 + beta*p)
// (written with beta, not 1/E, and beta_a with one division: the same
// numbers, fewer divisions in the generated simulator)
// Known limit of this density law (PHYSICS.md's linearisation, kept as the
// spec): with undissolved air, beta(p)*p is not the volume change, since
// beta_a is the tangent compressibility.  HLP22 at 40 degC with 0.5 % air:
// rho falls from 854.06 kg/m3 at 0.1 MPa to 853.77 at 0.7 MPa (d rho/dp < 0,
// against E > 0), is 0.5 % low at 10-21 MPa (the air compressed away) and
// 42 % low at the vacuum clamp.  The law consistent with E(p), d rho/dp =
// rho/E, is rho15/(1 + alfa*(T - 15))*((Af*p + Bf)/Bf)^(1/Af)*
// exp(air/kappa*p/(p + 1e5)); it would move the aileron's flows by ~0.2 %.
//   nu = nuT*(1 + 1.5*air)*(1 + 3e-8*p), capped at 2.5*nuT,
//   nuT from Walther / ASTM D341, log10 log10(nu[cSt] + 0.7) = WA - WB*log10(T[K]),
//   fitted through the two points (nu_a at Ta, nu_b at Tb).
// A subclass changes the defaults (datasheet points, density, compressibility);
// a task picks the liquid by class choice: `on Ehpcs(oil: HLP46(T = 60))`.
use "ports.nut";

/// Liquid base class: a mineral hydraulic oil of ISO VG 22 quality (the
/// defaults are those of HLP22).  Functions of pressure p [Pa, gauge]:
/// beta(p) [1/Pa], E(p) = 1/beta(p) [Pa], rho(p) [kg/m3], nu(p) [m2/s], mu(p) [Pa*s].
class Liquid {
  // The correlations take numbers: T, Ta, Tb are the numbers of degC and
  // nu_a, nu_b those of cSt, so they declare no unit (and are not checked);
  // a unit written on them (T = 60 [degC]) draws a warning, as it would be
  // converted to SI (333.15).
  param patm = 1e5 [Pa] "atmospheric pressure [Pa]; the reference of the air content";
  param T = 40 "temperature [degC]; PHYSICS.md: oil at 40 degC";
  param air = 0.005 [-] "undissolved air, volume fraction at atmospheric pressure [-]; PHYSICS.md: 0 ... 0.05";
  param kappa = 1.0 [-] "polytropic exponent of the air [-]; 1 isothermal (slow) ... 1.4 adiabatic (fast)";
  param rho15 = 870 [kg/m3] "density at 15 degC, atmospheric [kg/m3]; PHYSICS.md: 863-881 for HLP";
  param alfa = (4 + 0.1*T)*1e-4 [1/K] "volumetric thermal expansion [1/K]; PHYSICS.md";
  param Af = 14 - 0.1*(T - 20) [-] "pressure slope of the liquid bulk modulus [-]; PHYSICS.md (HLP22 and heavier)";
  param Bf = (18.4 - 0.10*(T - 20))*1e8 [Pa] "liquid bulk modulus at p = 0 [Pa]; PHYSICS.md (HLP22 and heavier)";
  param nu_a = 22 "viscosity point a [cSt]; ISO VG 22: 22 cSt at 40 degC (ISO 3448)";
  param Ta = 40 "temperature of point a [degC]; ISO 3448 reference temperature";
  param nu_b = 4.3 "viscosity point b [cSt]; typical HLP22 (VI ~ 100) datasheet value at 100 degC";
  param Tb = 100 "temperature of point b [degC]; the datasheet (ASTM D445) second point";
  param WB = (log10(log10(nu_a + 0.7)) - log10(log10(nu_b + 0.7)))/(log10(Tb + 273.15) - log10(Ta + 273.15)) [-] "Walther slope B [-]; derived: the line through both points (ASTM D341)";
  param WA = log10(log10(nu_a + 0.7)) + WB*log10(Ta + 273.15) [-] "Walther constant A [-]; derived (ASTM D341)";
  param nuT = (pow(10, pow(10, WA - WB*log10(T + 273.15))) - 0.7)*1e-6 [m2/s] "kinematic viscosity at T, atmospheric, no air [m2/s]; derived: Walther at T";
  param nucap = 2.5*nuT [m2/s] "upper limit of nu(p) [m2/s]; PHYSICS.md";
  fun pc(p) = max(p, -0.9e5);
  fun betaf(p) = 1/(Af*pc(p) + Bf);
  fun betaa(p) = air/kappa*patm/(pc(p) + patm)^2;
  fun beta(p) = betaf(p) + betaa(p);
  fun E(p) = 1/beta(p);
  fun rho(p) = rho15/(1 + alfa*(T - 15))*(1 + p*beta(p));
  fun nu(p) = min(nuT*(1 + 1.5*air)*(1 + 3e-8*pc(p)), nucap);
  fun mu(p) = rho(p)*nu(p);
}

/// HLP22: mineral hydraulic oil DIN 51524-2 HLP, ISO VG 22.
class HLP22 super Liquid {
  param nu_a = 22 "[cSt] at 40 degC; ISO 3448 VG 22 mid-point";
  param nu_b = 4.3 "[cSt] at 100 degC; typical HLP22 datasheet (VI ~ 100)";
  param rho15 = 870 [kg/m3] "[kg/m3]; typical HLP22 datasheet";
}

/// HLP46: mineral hydraulic oil DIN 51524-2 HLP, ISO VG 46.
class HLP46 super Liquid {
  param nu_a = 46 "[cSt] at 40 degC; ISO 3448 VG 46 mid-point";
  param nu_b = 6.8 "[cSt] at 100 degC; typical HLP46 datasheet (VI ~ 100)";
  param rho15 = 875 [kg/m3] "[kg/m3]; typical HLP46 datasheet";
}

/// MIL5606: aviation mineral hydraulic fluid of the MIL-PRF-5606 class (red oil).
/// Viscosity: typical values of a MIL-PRF-5606H fluid, 14.1 cSt at 40 degC and
/// 5.3 cSt at 100 degC (the specification's limits are >= 13.2 and >= 4.9,
/// PHYSICS.md).  The fluid is VI-improved (polymer); a two-point Walther fit
/// overestimates its viscosity below about -20 degC.  Compressibility: a light
/// mineral oil, assumed ~10 % more compressible than HLP (Bf 1.65e9 instead of
/// 1.84e9 Pa at 20 degC, smaller pressure slope) -- an assumption, not a
/// datasheet value.
class MIL5606 super Liquid {
  param nu_a = 14.1 "[cSt] at 40 degC; typical MIL-PRF-5606H (limit >= 13.2)";
  param nu_b = 5.3 "[cSt] at 100 degC; typical MIL-PRF-5606H (limit >= 4.9)";
  param rho15 = 872 [kg/m3] "[kg/m3]; typical MIL-PRF-5606H datasheet (0.86-0.88)";
  param Af = 11 - 0.1*(T - 20) [-] "[-]; assumption: light oil, smaller slope than HLP";
  param Bf = (16.5 - 0.10*(T - 20))*1e8 [Pa] "[Pa]; assumption: ~10 % below HLP";
}

/// Skydrol: fire-resistant phosphate-ester aviation fluid, SAE AS1241 type IV
/// (Skydrol LD-4 class).  Viscosity: typical datasheet values 10.8 cSt at
/// 37.8 degC (100 F) and 3.9 cSt at 98.9 degC (210 F); density about
/// 1.00 g/cm3 at 25 degC.  Compressibility: assumed equal to the mineral-oil
/// law (phosphate esters are reported slightly stiffer); thermal expansion
/// assumed (5 + 0.1*T)*1e-4 1/K.  Replace by datasheet values where they matter.
class Skydrol super Liquid {
  param nu_a = 10.8 "[cSt] at 37.8 degC; typical SAE AS1241 type IV datasheet";
  param Ta = 37.8 "[degC] (100 F); the datasheet point";
  param nu_b = 3.9 "[cSt] at 98.9 degC; typical SAE AS1241 type IV datasheet";
  param Tb = 98.9 "[degC] (210 F); the datasheet point";
  param rho15 = 1010 [kg/m3] "[kg/m3]; ~1.00 g/cm3 at 25 degC, extrapolated to 15 degC";
  param alfa = (5 + 0.1*T)*1e-4 [1/K] "[1/K]; assumption";
}

/// Small checks of the liquid laws (run with `nutc run liquids.nut -t NAME`).
class LiquidProbe {
  var oil: Liquid;
  var p = 10e6 [Pa] "pressure [Pa]", E [Pa] "bulk modulus [Pa]", rho [kg/m3] "density [kg/m3]", nu [m2/s] "kinematic viscosity [m2/s]";
  rel E = oil.E(p);
  rel rho = oil.rho(p);
  rel nu = oil.nu(p);
}

task liquid_hlp22 on LiquidProbe(oil: HLP22(T = 40)) {
  given p = sweep(0, 35e6, 8);
  find E, rho, nu;
  static;
}

task liquid_mil5606_cold on LiquidProbe(oil: MIL5606(T = -20)) {
  given p = sweep(0, 21e6, 4);
  find E, rho, nu;
  static;
}
