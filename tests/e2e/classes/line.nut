// A line (1 m, 8 mm bore, HLP22 at 40 degC) at steady flow: p1 - p2 =
// RL*Q + RT*Q*|Q|; and, without the turbulent part, the flow's rise through
// the inertance after a pressure step.
use "hydraulics.nut";

/// Forward and reverse at 1 MPa; flow from a given flow (H form).
task forward on Line { given p1 = 5.5e6, p2 = 4.5e6; find Q, RL, RT, L, rho; static; }
task reverse on Line { given p1 = 4.5e6, p2 = 5.5e6; find Q; static; }
task given_flow on Line { given Q1 = 5e-4, p2 = 0.3e6; find p1; static; }
/// Laminar only (no local losses, no friction factor): from rest, a 0.2 MPa drop.
task rise on Line(zeta = 0, lambda = 0) {
  given p1 = 5.1e6, p2 = 4.9e6;
  find Q, RL, L;
  transient(t1 = 0.02, dt = 1e-4, method = rk4);
}
