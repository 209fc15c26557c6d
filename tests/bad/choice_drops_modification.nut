// error: tests/bad/choice_drops_modification.nut:15:24: error: class 'Oil' chosen for 'p.fluid' has no member 'hard', which a modification of 'p.fluid' sets
// A class choice keeps the modifications written for the declared class:
// the task's choice is at fault, the modification is the note.
class Liquid { param rho = 870; }
class Water super Liquid { param rho = 1000, hard = 2; }
class Oil super Liquid { param rho = 860; }
class Pipe {
  var fluid: Water;
  var Q, dp;
  rel dp = fluid.rho*Q;
}
class Sys {
  var p: Pipe(fluid.hard = 3);
}
task t on Sys(p.fluid: Oil) { given p.Q = 1; find p.dp; static; }
