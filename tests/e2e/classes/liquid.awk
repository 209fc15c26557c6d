function log10(x) { return log(x)/log(10) }
function max(a, b) { return a > b ? a : b }
function min(a, b) { return a < b ? a : b }
# The liquid laws of PHYSICS.md (Grossschmidt-Harf style), for the tests of classes/liquids.nut:
#   beta_f = 1/(Af*p + Bf), beta_a = (air/kappa)/(p + 1e5)*1e5/(p + 1e5), p clamped at -0.9e5,
#   E = 1/(beta_f + beta_a), rho = rho15/(1 + alfa*(T - 15))*(1 + p/E),
#   nu = nuT*(1 + 1.5*air)*(1 + 3e-8*p) capped at 2.5*nuT, nuT from Walther (ASTM D341) through two points.
# liquid(T, air, rho15, Af, Bf, nu_a, Ta, nu_b, Tb, alfa): set the liquid's parameters
function liquid(t, a, r15, af, bf, na, ta, nb, tb, al,    wb, wa) {
  T = t; air = a; kappa = 1; rho15 = r15; Af = af; Bf = bf; alfa = al
  wb = (log10(log10(na + 0.7)) - log10(log10(nb + 0.7)))/(log10(tb + 273.15) - log10(ta + 273.15))
  wa = log10(log10(na + 0.7)) + wb*log10(ta + 273.15)
  nuT = (10^(10^(wa - wb*log10(T + 273.15))) - 0.7)*1e-6
  nucap = 2.5*nuT
}
# the concrete liquids of liquids.nut, by their defaults (datasheet points, density, compressibility)
function hlp22(t, a) { liquid(t, a, 870, 14 - 0.1*(t - 20), (18.4 - 0.1*(t - 20))*1e8, 22, 40, 4.3, 100, (4 + 0.1*t)*1e-4) }
function hlp46(t, a) { liquid(t, a, 875, 14 - 0.1*(t - 20), (18.4 - 0.1*(t - 20))*1e8, 46, 40, 6.8, 100, (4 + 0.1*t)*1e-4) }
function mil5606(t, a) { liquid(t, a, 872, 11 - 0.1*(t - 20), (16.5 - 0.1*(t - 20))*1e8, 14.1, 40, 5.3, 100, (4 + 0.1*t)*1e-4) }
function skydrol(t, a) { liquid(t, a, 1010, 14 - 0.1*(t - 20), (18.4 - 0.1*(t - 20))*1e8, 10.8, 37.8, 3.9, 98.9, (5 + 0.1*t)*1e-4) }
function oil(name, t, a) {
  if (name == "HLP22") hlp22(t, a); else if (name == "HLP46") hlp46(t, a)
  else if (name == "MIL5606") mil5606(t, a); else if (name == "Skydrol") skydrol(t, a)
  else { print "unknown liquid " name; exit 1 }
}
function pc(p) { return max(p, -0.9e5) }
function E(p) { return 1/(1/(Af*pc(p) + Bf) + air/kappa/(pc(p) + 1e5)*1e5/(pc(p) + 1e5)) }
function rho(p) { return rho15/(1 + alfa*(T - 15))*(1 + p/E(p)) }
function nu(p) { return min(nuT*(1 + 1.5*air)*(1 + 3e-8*pc(p)), nucap) }
function mu(p) { return rho(p)*nu(p) }
# the laminar resistance of hydraulics.nut (l, d given): Hagen-Poiseuille at the mean pressure
function rlam(pa, pb, l, d) { return 128*mu(0.5*(pa + pb))*l/(PI*d^4) }
BEGIN { PI = atan2(0, -1) }
