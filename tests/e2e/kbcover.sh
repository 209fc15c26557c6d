# The knowledge base's coverage rule (issue 18), checked rather than claimed: every class of classes/*.nut
#  (a) has its own section in docs/classes.md ("### Name"), and
#  (b) is exercised by an example: named in the code of a file under examples/ (a component, a super, a
#      task's class choice; not in a comment or a string), or a super or component of a class that is (the ports, laws and parts inside an element);
# and every example's model is run by a test script in tests/e2e/ (so the examples run in `make test`), every
# task of every example file plans, and docs/forms.md (the forms of the classes' instances there) lists them.
# `sh tests/e2e/kbcover.sh` prints a PASS/FAIL line per rule, and with KBCOVER_LIST=1 each class's verdict.
. tests/lib.sh
L=$TEST_OUT/kbcover.list
# class NAME super A, B { ... var x[N] [unit]: Type(...) ... }: one line per class "C name", per super
# "S name A", per component "P name Type"
awk '
  /^[ \t]*\/\// { next }
  match($0, /^[ \t]*class[ \t]+[A-Za-z_][A-Za-z0-9_]*/) {
    s = substr($0, RSTART, RLENGTH); sub(/^[ \t]*class[ \t]+/, "", s); cls = s; print "C", cls
    rest = substr($0, RSTART + RLENGTH)
    if (match(rest, /^[ \t]+super[ \t]+[^{]*/)) {
      sup = substr(rest, RSTART, RLENGTH); sub(/^[ \t]+super[ \t]+/, "", sup); n = split(sup, a, /[ \t]*,[ \t]*/)
      for (i = 1; i <= n; i++) { gsub(/[ \t]/, "", a[i]); if (a[i] != "") print "S", cls, a[i] }
    }
    next
  }
  cls != "" && match($0, /^[ \t]*var[ \t]+[A-Za-z_][A-Za-z0-9_]*(\[[^]]*\])?([ \t]*\[[^]]*\])?[ \t]*:[ \t]*[A-Za-z_][A-Za-z0-9_]*/) {
    t = substr($0, RSTART, RLENGTH); sub(/.*:[ \t]*/, "", t); print "P", cls, t
  }' classes/*.nut >"$L"
# the names in the examples' code: comments and strings left out (a class only mentioned does not count)
sed -e 's#//.*##' -e 's/"[^"]*"//g' $(find examples -name '*.nut') | grep -o -w '[A-Z][A-Za-z0-9_]*' | sort -u >"$TEST_OUT/kbcover.named"
awk -v list="${KBCOVER_LIST:-0}" '
  FILENAME == ARGV[1] { if ($1 == "C") { cls[$2] = 1; order[++n] = $2 } else { dep[$2] = dep[$2] " " $3 } next }
  FILENAME == ARGV[2] { named[$1] = 1; next }
  FILENAME == ARGV[3] { if ($0 ~ /^### /) { h = $2; doc[h] = 1 } next }
  END {
    # the closure: from the classes the examples name, through supers and components
    for (c in cls) if (c in named) { used[c] = "named"; q[++nq] = c }
    for (k = 1; k <= nq; k++) {
      m = split(dep[q[k]], d, " ")
      for (i = 1; i <= m; i++) if ((d[i] in cls) && !(d[i] in used)) { used[d[i]] = "inside " q[k]; q[++nq] = d[i] }
    }
    for (i = 1; i <= n; i++) {
      c = order[i]
      if (!(c in doc)) nodoc = nodoc " " c
      if (!(c in used)) noex = noex " " c
      if (list) printf "  %-22s %-4s %s\n", c, (c in doc) ? "doc" : "-", (c in used) ? used[c] : "NOT IN AN EXAMPLE"
    }
    print (nodoc == "") ? "PASS kbcover.every_class_in_classes_md (" n " classes)" : "FAIL kbcover.every_class_in_classes_md: not in docs/classes.md:" nodoc
    print (noex == "") ? "PASS kbcover.every_class_in_an_example (" n " classes)" : "FAIL kbcover.every_class_in_an_example: in no example:" noex
  }' "$L" "$TEST_OUT/kbcover.named" docs/classes.md
# every example's model (examples/NAME/NAME.nut) is run by a test script (the aileron's auxiliary files,
# identify.nut, linear.nut, ..., are run by the aileron's docs and demo; below, every task of every file plans)
miss=""
for d in examples/*/; do
  n=$(basename $d); f=examples/$n/$n.nut
  [ -f "$f" ] || continue
  grep -q -F "$f" tests/e2e/*.sh || grep -q -F "examples/$n/\$n.nut" tests/e2e/*.sh || miss="$miss $f"
done
if [ -z "$miss" ]; then echo "PASS kbcover.every_example_tested"; else echo "FAIL kbcover.every_example_tested: no test runs$miss"; fi
# docs/forms.md (the forms the planner gives each class's instances in the examples, scripts/forms-doc.sh) has
# a row for every class of classes/ that an example instantiates, and no other; the forms themselves follow the
# planner (a change to it may change them: rerun the script), so they are not compared here
NUTC="$NUTC" sh scripts/forms-doc.sh - >"$TEST_OUT/kbcover.forms.md" 2>"$TEST_OUT/kbcover.forms.err"
rows() { sed -n 's/^| `\([A-Za-z0-9_]*\)` | .*/\1/p' "$1" | sort -u; }
rows "$TEST_OUT/kbcover.forms.md" >"$TEST_OUT/kbcover.rows.want"; rows docs/forms.md >"$TEST_OUT/kbcover.rows.have"
if [ -s "$TEST_OUT/kbcover.rows.want" ] && cmp -s "$TEST_OUT/kbcover.rows.want" "$TEST_OUT/kbcover.rows.have"; then echo "PASS kbcover.forms_md_classes ($(wc -l <"$TEST_OUT/kbcover.rows.want") classes)"
else echo "FAIL kbcover.forms_md_classes: docs/forms.md's classes differ from what sh scripts/forms-doc.sh finds (rerun it): $(diff "$TEST_OUT/kbcover.rows.want" "$TEST_OUT/kbcover.rows.have" | head -4 | tr '\n' ' ')"; fi
if [ -s "$TEST_OUT/kbcover.forms.err" ]; then echo "FAIL kbcover.every_example_task_plans: $(head -3 "$TEST_OUT/kbcover.forms.err" | tr '\n' ' ')"; else echo "PASS kbcover.every_example_task_plans"; fi
