// error: tests/bad/choice_drops_modification_below.nut:15:18: error: class 'OilPipe' chosen for 'p' makes 'p.fluid' of class 'Oil', which has no member 'hard' that a modification sets
// The choice of a pipe brings its own liquid, which lacks a parameter
// that the system's declaration modifies.
class Liquid { param rho = 870; }
class Water super Liquid { param rho = 1000, hard = 2; }
class Oil super Liquid { param rho = 860; }
class Pipe { var Q, dp; }
class WaterPipe super Pipe { var fluid: Water; rel dp = fluid.rho*Q; }
class OilPipe super Pipe { var fluid: Oil; rel dp = fluid.rho*Q; }
class Sys {
  var p: WaterPipe(fluid.hard = 3);
  var x;
  rel x = p.dp;
}
task t on Sys(p: OilPipe) { given p.Q = 1; find x; static; }
