// The sharp orifice of the knowledge base (d = 1 mm, Cd = 0.62, HLP22 at
// 40 degC): turbulent flow at a large drop, and its regularisation through
// dp = 0 (finite slope, no jump).
use "hydraulics.nut";

/// Forward flow at a supply-to-return drop.
task flow on SharpOrifice { given p1 = 21e6, p2 = 0.3e6; find Q, Q2, rho, pcr; static; }
/// Reverse flow: the same drop the other way.
task reverse on SharpOrifice { given p1 = 0.3e6, p2 = 21e6; find Q; static; }
/// A sweep through dp = 0, +-6 pcr around 1 MPa (pcr ~ 54 Pa).
task through on SharpOrifice { given p2 = 1e6, p1 = sweep(1e6 - 320, 1e6 + 320, 129); find Q; static; }
/// Three points 0.01 Pa apart at dp = 0: the slope there.
task slope on SharpOrifice { given p2 = 1e6, p1 = sweep(1e6 - 0.01, 1e6 + 0.01, 3); find Q, pcr, rho; static; }
/// The inverse (G form): the upstream pressure that passes a given flow.
task inverse on SharpOrifice { given Q = 1e-4, p2 = 0.3e6; find p1; static; }
