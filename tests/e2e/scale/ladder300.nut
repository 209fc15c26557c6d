// bench/gen.sh rcladder 300: 604 parameters, so the simulator fills its
// parameter tables at startup (C loops), not from initialisers.
// RC ladder / transmission line of N = 300 segments.  A segment is a
// four-port: left port (v1, i1), right port (v2, i2); its resistor carries
// i1 from v1 to v2, its capacitor to ground sits at v2.
class FourPort {
  var v1, i1, v2, i2;
  alias left = (v1, i1), right = (v2, i2);
}
class RCSegment super FourPort {
  param R = 1, C = 1;
  rel v1 - v2 = R*i1;
  rel C*der(v2) = i1 - i2;
}
class Ladder {
  param N = 300, Rtot = 1, Ctot = 1;
  var seg[N]: RCSegment(R = Rtot/N, C = Ctot/N);
  var u;
  rel seg[1].v1 = u;
  for k in 1 .. N-1 { rel seg[k].right = seg[k+1].left; }
  rel seg[N].i2 = 0;               // open end
}
task sim on Ladder {
  given u = 1;
  find seg[1].i1, seg[300].v2;
  transient(t1 = 1, dt = 0.01, method = cvode);
}
