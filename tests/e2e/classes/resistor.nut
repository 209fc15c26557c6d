// One resistor, four contexts: the laminar resistance of the knowledge base
// (Hagen-Poiseuille, viscosity at the mean pressure) takes the form Y, Z, G
// or H that the givens leave it.  Z needs a second relation on the
// pressures: RL = rl(p1, p2), whose viscosity grows with the pressure, so a
// given resistance fixes the pressure level (a capillary viscometer read
// backwards) while the flow fixes the drop.
use "hydraulics.nut";

/// Y: both pressures known, the flow follows.
task y on LaminarResistance { given p1 = 10e6, p2 = 4e6; find Q, RL; static; }
/// Z: the flow through both ports and the resistance known, both pressures follow.
task z on LaminarResistance { given Q1 = 2e-5, RL = 1.5e11; find p1, p2; static; }
/// G: the pressure on the left and the flow from the right known.
task g on LaminarResistance { given p1 = 10e6, Q2 = 2e-5; find p2, RL; static; }
/// H: the flow from the left and the pressure on the right known.
task h on LaminarResistance { given Q1 = 2e-5, p2 = 4e6; find p1, RL; static; }
