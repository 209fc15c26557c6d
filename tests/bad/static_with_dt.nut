// error: tests/bad/static_with_dt.nut:3:48: error: 'dt' is a setting of transient tasks; a static task takes only 'loops'
class C { var x; rel x = 1; }
task t on C { find x; static(loops = wegstein, dt = 0.1); }
