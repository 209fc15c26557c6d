// error: tests/bad/static_setting_typo.nut:3:35: error: unknown static setting 'loop' (loops); did you mean 'loops'?
class Net { var p = 1, q; rel q = p*p; rel q + p = 6; }
task s on Net { find p, q; static(loop = kinsol); }
