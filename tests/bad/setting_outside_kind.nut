// error: tests/bad/setting_outside_kind.nut:4:36: error: 'loops' is a setting of the task's kind: write it in its parentheses, static(loops = ...)
// A kind's setting written as a task item (was: "optimises nothing").
class Net { var p = 1, q; rel q = p*p; rel q + p = 6; }
task s on Net { find p, q; static; loops = kinsol; }
