// Linear analysis and frequency response of the aileron EHPCS at its static
// point (Uin = 0, T = 0): poles, the position loop Uin -> fi and the
// dynamic compliance T -> fi, by the linear model and by sine runs of the
// nonlinear model (docs/aileron.md, "Frequency response").
use "aileron.nut";

/// The poles of the whole chain at rest, with damping and participation.
task poles on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  linear(inputs = (Uin, T));
}

/// Position loop and compliance by the linear model, 0.05 to 200 Hz.
task bode on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  frequency(f1 = 0.05, f2 = 200, n = 60, inputs = (Uin, T));
}

/// The dynamic stiffness fi -> T the other way round: the surface's angle
/// given (at the static point of `poles`, where T = 0), the torque found.
/// fi's velocity and acceleration enter the model (om, der(om)): in the
/// frequency domain they are j*w and -w^2 times fi (docs/simulation.md).
task stiffness on Ehpcs {
  given Uin = 0, fi = -0.00094440754843211914, pp = 21e6, pt = 0.3e6;
  find T;
  frequency(f1 = 0.05, f2 = 200, n = 60, inputs = (fi));
}

/// The position loop by sine runs at a small command amplitude (10 mV:
/// the valve stays near null) ...
task sine_small on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  frequency(f1 = 0.05, f2 = 10, n = 5, inputs = (Uin), method = sine, amplitude = 0.01);
}

/// ... and at 2 V, where the amplifier's current limit (8 mA) and the
/// valve's flow saturate: the describing function.
task sine_large on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  frequency(f1 = 0.05, f2 = 10, n = 7, inputs = (Uin), method = sine, amplitude = 2);
}

/// The compliance T -> fi by sine runs at 100 N*m.
task sine_torque on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  frequency(f1 = 0.05, f2 = 10, n = 5, inputs = (T), method = sine, amplitude = 100);
}

/// The dynamic stiffness fi -> T by sine runs of the nonlinear model (fi
/// = fi0 + a sin(wt) given, om and der(om) its derivatives), at 1e-6 rad:
/// the spool stays inside its 3 um overlap, as in the linear model ...
task stiffness_sine_small on Ehpcs {
  given Uin = 0, fi = -0.00094440754843211914, pp = 21e6, pt = 0.3e6;
  find T;
  frequency(f1 = 1, f2 = 20, n = 4, inputs = (fi), method = sine, amplitude = 1e-6);
}

/// ... and at 0.1 rad, where the dragged piston opens the valve to the
/// amplifier's 8 mA limit and the load pressure to the supply's.
task stiffness_sine_large on Ehpcs {
  given Uin = 0, fi = -0.00094440754843211914, pp = 21e6, pt = 0.3e6;
  find T;
  frequency(f1 = 1, f2 = 20, n = 7, inputs = (fi), method = sine, amplitude = 0.1);
}
