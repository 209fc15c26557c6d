// The crank mechanism and the pilot stage of the knowledge base against
// their closed forms.
use "hydraulics.nut";

/// Crank (r = 0.155 m, L0 = 0.45 m) over +-0.3 rad at unit angular velocity
/// and a 1 kN rod force: stroke, rod velocity (= kvr) and torque.
task crank on Crank { given fic = sweep(-0.3, 0.3, 61), omc = 1, Fr = 1000; find xr, vr, TFr; static; }

/// Nozzle-and-flapper valve at null (h = 0) and with the flapper 5 um towards
/// nozzle b, spool at rest: the end pressures from the orifice balances.
task pilot_null on NozzleFlapperValve { given p1 = 21e6, p2 = 0.3e6, z = 0, vz = 0, h = 0; find pa, pb, Q1, Q2, Fhd; static; }
task pilot_h on NozzleFlapperValve { given p1 = 21e6, p2 = 0.3e6, z = 0, vz = 0, h = 5e-6; find pa, pb, Q1, Fhd; static; }

/// The piston orifice Q5 between the chambers at 10 MPa.
task q5 on PistonOrifice { given p1 = 15.3e6, p2 = 5.3e6; find Q; static; }
