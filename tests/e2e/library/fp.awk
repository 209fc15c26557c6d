# The smooth functions of classes/smooth.nut and the edge law of EdgeLaw,
# written out for tests/e2e/library.sh (with liquid.awk of tests/e2e/classes).
function sq(x) { return x*x }
function sp(x, e) { return 0.5*(x + sqrt(x*x + e*e)) }
function sabs(x, e) { return sqrt(x*x + e*e) }
function sclamp(u, e) { return 0.5*(sqrt(u*u + e*e) - sqrt((u - 1)^2 + e*e) + 1) }
function smin(a, b, e) { return 0.5*(a + b - sqrt((a - b)^2 + e*e)) }
function sstep(x, e) { return 0.5*(1 + x/sqrt(x*x + e*e)) }
function tanh(x,   e) { if (x < 0) return -tanh(-x); e = exp(-2*x); return (1 - e)/(1 + e) }
# q(dp, A, rho): the edge law, Cd = 0.62, pcr = 5e4 Pa (EdgeLaw's defaults)
function q(dp, A, r) { return 0.62*A*sqrt(2/r)*dp/(dp*dp + 5e4*5e4)^0.25 }
function qm(pa, pb, A) { return q(pa - pb, A, rho(0.5*(pa + pb))) }
function smax(a, b, e) { return 0.5*(a + b + sqrt((a - b)^2 + e*e)) }
