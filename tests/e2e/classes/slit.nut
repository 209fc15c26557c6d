// The servo valve slit resistor of the knowledge base (ServoSlit defaults:
// spool 4.15 mm, port width 9.33 mm, 3 um overlap, radial clearance 6 um,
// edge radius 1 um; HLP22 at 40 degC): overlapped, it leaks like an annular
// gap, Q proportional to dp; open, it is an orifice, Q proportional to
// sqrt(dp); in between the law is joined smoothly.
use "hydraulics.nut";

/// Deeply overlapped (x = -203 um), eccentric spool (ecc 0.5): gap leakage.
task leak on ServoSlit(ecc = 0.5) { given p1 = 1.5e6, p2 = 0.5e6, z = -200e-6; find Q, L, a; static; }
/// The same at twice the drop, same mean pressure.
task leak2 on ServoSlit(ecc = 0.5) { given p1 = 2e6, p2 = 0, z = -200e-6; find Q; static; }
/// Half the overlap (x = -103 um).
task leak_half on ServoSlit(ecc = 0.5) { given p1 = 1.5e6, p2 = 0.5e6, z = -100e-6; find Q; static; }
/// Wide open (x = 197 um) at 10 MPa: an orifice of width w and opening x.
task open on ServoSlit { given p1 = 10.3e6, p2 = 0.3e6, z = 200e-6; find Q, Fz, a; static; }
/// The same opening at a quarter of the drop, same mean pressure.
task open4 on ServoSlit { given p1 = 6.55e6, p2 = 4.05e6, z = 200e-6; find Q; static; }
/// Across the metering edge: from 30 um overlap to 30 um opening.
task edge on ServoSlit { given p1 = 10.3e6, p2 = 0.3e6, z = sweep(-27e-6, 33e-6, 121); find Q, Fz; static; }
