#!/bin/sh
# bench/aileron/modes.sh — hand estimates of the aileron EHPCS's mechanical
# and hydraulic modes from the parameter values of AileronParams (written
# out here, independent of the compiler): the chain
#   ground -kfix- body (mcy) -k_h- piston (mpi) -kr- crank (Ic/r^2) -ca/r^2- surface (I/r^2)
# with the oil springs of both chambers k_h = A^2*Ee*(1/V1 + 1/V2) between
# piston and body, everything reflected to the rod (kvr = r at mid stroke);
# undamped normal modes by Jacobi rotations.  Then the "knock" variant of
# tests/e2e/aileron/checks.nut (stiff linkage, mount and torsion).
awk 'function beta(p) { return 1/(9*p + 1.45e9) + 0.005*1e5/((p + 1e5)^2) }
function modes(k0, k1, k2, k3, m0, m1, m2, m3,   K, A, n, i, j, p, q, th, c, s, aip, aiq, apj, aqj, sw, f, out) {
  n = 4; m[0] = m0; m[1] = m1; m[2] = m2; m[3] = m3
  for (i = 0; i < n; i++) for (j = 0; j < n; j++) K[i, j] = 0
  K[0, 0] = k0
  K[0, 0] += k1; K[1, 1] += k1; K[0, 1] -= k1; K[1, 0] -= k1
  K[1, 1] += k2; K[2, 2] += k2; K[1, 2] -= k2; K[2, 1] -= k2
  K[2, 2] += k3; K[3, 3] += k3; K[2, 3] -= k3; K[3, 2] -= k3
  for (i = 0; i < n; i++) for (j = 0; j < n; j++) A[i, j] = K[i, j]/sqrt(m[i]*m[j])
  for (sw = 0; sw < 60; sw++) for (p = 0; p < n; p++) for (q = p + 1; q < n; q++) {
    if (A[p, q] == 0) continue
    th = 0.5*atan2(2*A[p, q], A[q, q] - A[p, p]); c = cos(th); s = sin(th)
    for (i = 0; i < n; i++) { aip = A[i, p]; aiq = A[i, q]; A[i, p] = c*aip - s*aiq; A[i, q] = s*aip + c*aiq }
    for (j = 0; j < n; j++) { apj = A[p, j]; aqj = A[q, j]; A[p, j] = c*apj - s*aqj; A[q, j] = s*apj + c*aqj } }
  for (i = 0; i < n; i++) f[i] = sqrt(A[i, i])/(2*3.141592653589793)
  for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (f[j] < f[i]) { t = f[i]; f[i] = f[j]; f[j] = t }
  out = sprintf("%.4g Hz, %.4g Hz, %.4g Hz, %.4g Hz", f[0], f[1], f[2], f[3]); return out }
BEGIN {
  A = 5.71e-3; V = 0.17*A*0.12 + A*0.06; p = 0.5*(21e6 + 0.3e6); Ewall = 5e-3*2.1e11/0.09765
  E = 1/beta(p); Ee = 1/(beta(p) + 1/Ewall); r = 0.155
  kh = A^2*Ee*(2/V); kh0 = A^2*E*(2/V); meq = 8 + (177 + 1)/r^2
  printf "oil at %.4g MPa: E = %.4g Pa, with the walls Ee = %.4g Pa; V1 = V2 = %.4g m3\n", p/1e6, E, Ee, V
  printf "k_h = A^2*Ee*(1/V1 + 1/V2) = %.4g N/m (rigid walls %.4g); m_eq = mpi + (I + Ic)/r^2 = %.5g kg\n", kh, kh0, meq
  printf "hydraulic frequency alone sqrt(k_h/m_eq): %.4g Hz (rigid walls %.4g Hz)\n", sqrt(kh/meq)/(2*3.141592653589793), sqrt(kh0/meq)/(2*3.141592653589793)
  ks = 1/(1/kh + 1/1.87e7 + 1/1.25e7 + r^2/5e6)
  printf "in series with linkage 1.87e7, mount 1.25e7, torsion 5e6/r^2 N/m: %.4g N/m -> %.4g Hz\n", ks, sqrt(ks/meq)/(2*3.141592653589793)
  printf "normal modes of the chain (nominal): %s\n", modes(1.25e7, kh, 1.87e7, 5e6/r^2, 12, 8, 1/r^2, 177/r^2)
  printf "normal modes, knock variant (kr = kfix = 1e11, ca = 2.4e9): %s\n", modes(1e11, kh, 1e11, 2.4e9/r^2, 12, 8, 1/r^2, 177/r^2)
  k = 1/(1/kh + 1/1e11 + 1/1e11 + r^2/2.4e9) + 10e3*2.5*0.5*0.55/r^2
  printf "knock estimate: k = %.4g N/m, f = %.5g Hz\n", k, sqrt(k/meq)/(2*3.141592653589793)
}'
