BEGIN { hlp22(40, 0.005); sd = 4.15e-3; k = 0.716; w = k*PI*sd; z0 = -3e-6; dir = 1; cr = 6e-6; re = 1e-6; Cd = 0.62; Cv = 0.98; th = 69*PI/180; Rc = 10 }
function xf(z) { return z0 + dir*z }
function xof(z) { return 0.5*(xf(z) + sqrt(xf(z)^2 + re^2)) }
function Lf(z) { return xof(z) - xf(z) }
function af(z) { return sqrt(xof(z)^2 + cr^2) }
function rt(pa, pb, z) { return rho((pa + pb)/2)/(2*(Cd*w*af(z))^2) }
function rl(pa, pb, z) { pm = (pa + pb)/2; return 12*mu(pm)*Lf(z)/(w*cr^3*(1 + 1.5*ecc^2)) + rt(pa, pb, z)*Rc*w*nu(pm)/2 }
function qs(pa, pb, z,   dp) { dp = pa - pb; return 2*dp/(rl(pa, pb, z) + sqrt(rl(pa, pb, z)^2 + 4*rt(pa, pb, z)*(dp < 0 ? -dp : dp))) }
function fz(pa, pb, z) { return -dir*rho((pa + pb)/2)*qs(pa, pb, z)^2*cos(th)/(Cd/Cv*w*af(z)) }
