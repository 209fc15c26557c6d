// 10^5 variables equal in a row: alias elimination leaves one variable and
// the plan a single step.
class Chain {
  param N = 100000;
  var x[N];
  for i in 1 .. N-1 { rel x[i] = x[i+1]; }
}
task far on Chain { given x[1] = 3; find x[100000]; static; }
