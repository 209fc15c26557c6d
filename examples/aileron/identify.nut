// identify.nut -- identification and tuning on the aileron EHPCS
// (aileron.nut), by NLopt inside the generated simulator (docs/optimisation.md,
// docs/aileron.md "Identification and tuning").
//
//   measure   the "measured" position step response: the model itself with
//             known values, a valve port 16 % narrower than the nominal one
//             (par.k = 0.6 instead of 0.7156) and twice the piston seal
//             friction (par.Fcp = 400 N instead of 200 N)
//   identify  both back from that response, starting from the nominal values
//   tune      the position loop gain for the fastest step response with at
//             most 5 % overshoot
//
//   nutc run identify.nut -t measure -o measured.csv
//   nutc run identify.nut -t identify --data measured.csv --plot identify.svg
//   nutc run identify.nut -t tune --response tune.csv --plot tune.svg
//
// CVODE at tight tolerances: an adaptive integrator's result moves by about
// rtol when a parameter moves, which the optimiser sees as a rough objective.
use "aileron.nut";

/// The synthetic measurement: a 1 V command step, fi sampled every 1 ms.
task measure on Ehpcs(par.k = 0.6, par.Fcp = 400) {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  find fi, om, Iin;
  transient(t1 = 0.4, dt = 1e-3, method = cvode, rtol = 1e-9, atol = 1e-12);
}

/// The servo valve's flow gain (its port width, par.k = width/(pi d)) and the
/// piston seal friction from the measured angle.
task identify on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  find fi;
  transient(t1 = 0.4, dt = 1e-3, method = cvode, rtol = 1e-9, atol = 1e-12);
  vary par.k in [0.2, 2] = 0.7156, par.Fcp in [0, 2000] = 200;
  fit fi to "measured.csv";
  xtol = 1e-8;
  plot fi;
}

/// The position loop gain (par.Kf, A/m) for the fastest response to the 1 V
/// step (the least integral square error against the commanded 0.0645 rad)
/// with at most 5 % overshoot over the final value.
task tune on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  find fi;
  transient(t1 = 0.6, dt = 1e-3, method = cvode, rtol = 1e-8, atol = 1e-12);
  vary par.Kf in [0.3, 8] = 1;
  minimize integral((fi - 0.0645)^2);
  subject to max(fi) <= 1.05*final(fi);
  xtol = 1e-6;
  plot fi;
}
