// Units with powers that are not whole (compiler/units.c: UDUNITS-2 reads
// 'Pa^0.5' as Pa^0 times 5, so nutc takes such a unit apart itself).
// An orifice's flow coefficient: Q = Kv*sqrt(dp).
class Orifice {
  param Kv = 2e-8 [m^3/(s*Pa^0.5)];
  param Kl = 1.5 [L/(min*bar^(1/2))];     // a catalogue's spelling
  var dp [Pa], Q [m^3/s], Ql [L/min];
  rel Q = Kv*sqrt(dp);
  rel Ql = Kl*sqrt(dp);
}
task flow on Orifice { given dp = 4e6; find Q, Ql [L/min]; static; }
// both sides of a unit raised: (m/s)^0.5 * kg shown as kg*m^(1/2)/s^0.5
class Root { param a = 3 [(m/s)^0.5*kg]; var x [kg*m^(1/2)/s^0.5]; rel x = a; }
task root on Root { find x; static; }
