// The liquids of the knowledge base: bulk modulus, density and viscosity at
// known pressures, temperatures and air contents (LiquidProbe of
// liquids.nut: p -> E, rho, nu), and the Walther fit at its two points.
use "liquids.nut";

/// HLP22 at 40 degC without air, from below the vacuum clamp to 1 MPa and up to 35 MPa.
task dry_low on LiquidProbe(oil: HLP22(air = 0)) { given p = sweep(-1e5, 1e6, 12); find E, rho, nu; static; }
task dry on LiquidProbe(oil: HLP22(air = 0)) { given p = sweep(0, 35e6, 8); find E, rho, nu; static; }
/// ... with 0.5 % undissolved air (the default), isothermal air.
task air_low on LiquidProbe(oil: HLP22) { given p = sweep(-1e5, 1e6, 12); find E, rho, nu; static; }
task air on LiquidProbe(oil: HLP22) { given p = sweep(0, 35e6, 8); find E, rho, nu; static; }
/// ... with 5 % air, adiabatic (kappa 1.4), cold.
task air5 on LiquidProbe(oil: HLP22(air = 0.05, kappa = 1.4, T = 0)) { given p = sweep(-1e5, 1e6, 12); find E, rho, nu; static; }
/// The other liquids at their defaults, hot and cold.
task hlp46 on LiquidProbe(oil: HLP46(T = 60)) { given p = sweep(0, 35e6, 8); find E, rho, nu; static; }
task mil5606 on LiquidProbe(oil: MIL5606(T = -20)) { given p = sweep(0, 35e6, 8); find E, rho, nu; static; }
task skydrol on LiquidProbe(oil: Skydrol(T = 80)) { given p = sweep(0, 35e6, 8); find E, rho, nu; static; }
/// Density at 15 degC, atmospheric, no air: rho15 itself.
task rho15 on LiquidProbe(oil: HLP22(T = 15, air = 0)) { given p = 0; find rho; static; }

/// Walther fit points: no air, atmospheric pressure, at each datasheet temperature.
task w_hlp22_a on LiquidProbe(oil: HLP22(air = 0, T = 40)) { given p = 0; find nu; static; }
task w_hlp22_b on LiquidProbe(oil: HLP22(air = 0, T = 100)) { given p = 0; find nu; static; }
task w_hlp46_a on LiquidProbe(oil: HLP46(air = 0, T = 40)) { given p = 0; find nu; static; }
task w_hlp46_b on LiquidProbe(oil: HLP46(air = 0, T = 100)) { given p = 0; find nu; static; }
task w_mil5606_a on LiquidProbe(oil: MIL5606(air = 0, T = 40)) { given p = 0; find nu; static; }
task w_mil5606_b on LiquidProbe(oil: MIL5606(air = 0, T = 100)) { given p = 0; find nu; static; }
task w_skydrol_a on LiquidProbe(oil: Skydrol(air = 0, T = 37.8)) { given p = 0; find nu; static; }
task w_skydrol_b on LiquidProbe(oil: Skydrol(air = 0, T = 98.9)) { given p = 0; find nu; static; }
