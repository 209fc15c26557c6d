// SciMLBenchmarks RCCircuit, N = 40: source u = sin(2 pi 10 t), resistor k
// (R = 1/k) from node k-1 to node k, capacitor k (C = 1/k^2) at node k;
// w[k] = v[k]/k, v[k](0) = k.  i[k] is the current through resistor k.
class RCCircuit {
  param N = 40, f = 10, pi = 3.141592653589793;
  var w[N] = 1, i[N];
  var u;
  rel u = sin(2*pi*f*time);
  rel u - w[1] = i[1];
  for k in 2 .. N { rel (k - 1)*w[k-1] - k*w[k] = (1/k)*i[k]; }
  for k in 1 .. N-1 { rel (1/k)*der(w[k]) = i[k] - i[k+1]; }
  rel (1/N)*der(w[N]) = i[N];
}
task rc on RCCircuit {
  find w[1], w[20], w[40];
  transient(t1 = 0.005, dt = 2e-6, method = rk4);
}
