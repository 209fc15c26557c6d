# nutc plan, plan --why, graph and the structural diagnosis.
#  - plans of small models against expected texts written by hand
#    (tests/e2e/explain/*.expected: each line reasoned out, see the models);
#  - the multi-port forms of the servo valve's slits against the seed
#    paper's Tables 4-6;
#  - every kind of diagnosis on a purpose-built broken task, exactly;
#  - the DOT output accepted by Graphviz, oriented as planned, nested.
. tests/lib.sh
D=tests/e2e/explain
O=$TEST_OUT/explain
mkdir -p "$O"

# expect_text NAME EXPECTED-FILE ACTUAL-FILE
expect_text() {
  if diff "$2" "$3" >"$O/$1.diff" 2>&1; then echo "PASS $1"
  else echo "FAIL $1: output differs from $2"; head -20 "$O/$1.diff"; fi
}

# ---- plans, line by line --------------------------------------------------------
for t in y g h loop chain; do
  "$NUTC" plan $D/resistor.nut -t $t >"$O/$t.out" 2>&1
  expect_text explain.plan_$t $D/$t.expected "$O/$t.out"
done
"$NUTC" plan $D/tank.nut -t fill >"$O/fill.out" 2>&1
expect_text explain.plan_transient $D/fill.expected "$O/fill.out"
"$NUTC" plan $D/servo.nut -t pq13 >"$O/pq13.out" 2>&1
expect_text explain.plan_servo_pair $D/pq13.expected "$O/pq13.out"
"$NUTC" plan $D/resistor.nut -t chain --why r2.p1 >"$O/why_chain.out" 2>&1
expect_text explain.why_computable $D/why_chain.expected "$O/why_chain.out"
"$NUTC" plan $D/resistor.nut -t chain --why ps >"$O/why_given.out" 2>&1
expect_grep explain.why_given "^'ps' is given: ps = 10000000 ($D/resistor.nut:21)$" "$O/why_given.out"
expect_status explain.why_unknown_name 1 "$NUTC" plan $D/resistor.nut -t y --why nothere
expect_grep explain.why_unknown_name_msg "has no variable 'nothere'" "$TEST_OUT/last.err"

# ---- the paper's forms ------------------------------------------------------------
# form TASK ELEMENT WANT: the summary line "  ELEMENT: WANT ..." of nutc plan
form() {
  "$NUTC" plan $D/servo.nut -t "$1" >"$O/form.out" 2>&1
  got=$(awk -v e="$2:" '$1 == e { print $2; exit }' "$O/form.out")
  if [ "$got" = "$3" ]; then echo "PASS explain.form_$1_$2"
  else echo "FAIL explain.form_$1_$2: got '$got', want '$3' (the paper)"; fi
}
# Table 4: one slit resistor
form rs1_g '(root)' G/C;  form rs1_y '(root)' Y/C
form rs2_g '(root)' GD/;  form rs2_y '(root)' YD/
form rs3_h '(root)' H/C;  form rs3_y '(root)' Y/C
form rs4_h '(root)' HD/;  form rs4_y '(root)' YD/
# Table 5: slits in pairs with the tee IE (PQ: chamber flow given, QQ: chamber pressure given)
form pq13 rs1 G/C;  form pq13 rs3 Y/C;  form pq13 ie G/C
form qq13 rs1 Y/C;  form qq13 rs3 Y/C;  form qq13 ie H/C
form pq24 rs2 GD/;  form pq24 rs4 YD/;  form pq24 ie ZC/
form qq24 rs2 YD/;  form qq24 rs4 YD/;  form qq24 ie GD/
# Table 6: the pair as one element
form pq13 '(root)' G/DC;  form qq13 '(root)' Y/DC
form pq24 '(root)' HCD/;  form qq24 '(root)' YCD/
# the whole valve: each pair keeps its form inside the larger system
form blocked p13 G/DC;  form blocked p24 HCD/;  form blocked p13.rs1 G/C;  form blocked p24.ie ZC/

# ---- diagnosis ----------------------------------------------------------------------
diag() {  # diag FILE TASK EXPECTED [--why X]
  f=$1; t=$2; e=$3; shift 3
  "$NUTC" plan "$f" -t "$t" "$@" >"$O/$t.stdout" 2>"$O/$t.err"; st=$?
  if [ $st -eq 1 ]; then echo "PASS explain.diag_${t}_status"; else echo "FAIL explain.diag_${t}_status: $st, want 1"; fi
  expect_text explain.diag_$t "$e" "$O/$t.err"
}
diag $D/resistor.nut z $D/z.expected
for t in under over three mixed nowhere condition subtask index ders atrest; do
  diag $D/diag.nut $t $D/$t.expected
done
diag $D/diag.nut under $D/why_under.expected --why b
# the fixes the diagnoses propose do make the tasks plannable
cat >"$O/fixed.nut" <<'EOF'
class Free { var a, b, c; rel c = a + b; }
task under on Free { given a = 1, b = 2; find c; static; }
class Gear {
  param J1 = 1, J2 = 2;
  var w1 = 0, w2 = 0, T, Tg;
  rel J1*der(w1) = T - Tg;
  rel J2*der(w2) = 2*Tg;
  rel der(w2) = 2*der(w1);
}
task index on Gear { given T = 1; find w1, w2; transient(t1 = 1); }
EOF
expect_status explain.fix_under 0 "$NUTC" plan "$O/fixed.nut" -t under
expect_status explain.fix_index 0 "$NUTC" plan "$O/fixed.nut" -t index
expect_status explain.check_reports_diagnosis 1 "$NUTC" check $D/diag.nut
expect_grep explain.check_diagnosis_text "cannot compute\|over-determined" "$TEST_OUT/last.err"

# ---- graphs ------------------------------------------------------------------------------
ok=0; bad=""
for spec in resistor.nut:y resistor.nut:g resistor.nut:h resistor.nut:loop resistor.nut:chain tank.nut:fill \
            servo.nut:pq13 servo.nut:qq24 servo.nut:blocked ../core/method.nut:dottie ../core/triangle.nut:sides \
            ../core/steady.nut:moving ../core/orifices.nut:curve; do
  f=$D/${spec%%:*}; t=${spec##*:}
  for mode in "" --all; do
    if "$NUTC" graph $f -t $t $mode >"$O/g.dot" 2>"$O/g.err" && dot -Tsvg "$O/g.dot" >/dev/null 2>"$O/dot.err" && \
       ! grep -q . "$O/dot.err"; then ok=$((ok + 1)); else bad="$bad $spec$mode"; fi
  done
done
if [ -z "$bad" ]; then echo "PASS explain.dot_accepted_$ok"; else echo "FAIL explain.dot_accepted:$bad"; cat "$O/dot.err"; fi

# oriented as planned: y computes Q (v2) from p1 (v0) and p2 (v1) with the one relation r0
"$NUTC" graph $D/resistor.nut -t y >"$O/y.dot"
expect_grep explain.dot_input_edge_p1 '^  v0 -> r0;$' "$O/y.dot"
expect_grep explain.dot_input_edge_p2 '^  v1 -> r0;$' "$O/y.dot"
expect_grep explain.dot_output_edge '^  r0 -> v2 \[penwidth=1.6\];$' "$O/y.dot"
expect_grep explain.dot_given 'v0 \[shape=ellipse, style=filled, fillcolor="#cdeccd"' "$O/y.dot"
expect_grep explain.dot_goal 'v2 \[shape=ellipse, style=filled, fillcolor="#fff2b3", peripheries=2' "$O/y.dot"
expect_true explain.dot_y_three_edges "$(grep -c -- ' -> ' "$O/y.dot") == 3"
# g: the same relation turned round
"$NUTC" graph $D/resistor.nut -t g >"$O/g.dot"
expect_grep explain.dot_turned '^  r0 -> v1 \[penwidth=1.6\];$' "$O/g.dot"
# the loop: r1 (rel 0) computes r1.Q (v4), r2 (rel 1) closes the loop on the tear r1.p2 (v3)
"$NUTC" graph $D/resistor.nut -t loop >"$O/loop.dot"
expect_grep explain.dot_loop_inner '^  r0 -> v4 \[penwidth=1.6, color="#c00000"\];$' "$O/loop.dot"
expect_grep explain.dot_loop_closed '^  r1 -> v3 \[penwidth=1.6, color="#c00000"\];$' "$O/loop.dot"
expect_grep explain.dot_tear 'v3 \[.*penwidth=2.5, label="p2\\n(tear)"\]' "$O/loop.dot"
expect_grep explain.dot_cluster_form 'label="r2: Resistor — H"' "$O/loop.dot"
# transient: der(c.p) (v11) integrates into the state c.p (v2)
"$NUTC" graph $D/tank.nut >"$O/fill.dot"
expect_grep explain.dot_integrated '^  v11 -> v2 \[style=dashed, color="#3060c0", label="integrated"' "$O/fill.dot"
# nested clusters by instance path: p13 holds rs1, rs3, ie
"$NUTC" graph $D/servo.nut -t blocked >"$O/valve.dot"
nest=$(awk '/subgraph cluster_/ { depth++ }
            /label="p13: Pair13/ { p13 = depth }
            /label="rs1: SlitR/ { if (p13 && depth == p13 + 1) inside++ }
            /^ *}$/ { if (depth == p13) p13 = 0; depth-- }
            END { print inside + 0 }' "$O/valve.dot")
expect_true explain.dot_nested_clusters "$nest == 1"
expect_true explain.dot_eight_clusters "$(grep -c 'subgraph cluster_' "$O/valve.dot") == 8"
# --all: every edge without direction, the givens still marked
"$NUTC" graph $D/resistor.nut -t loop --all >"$O/all.dot"
expect_true explain.dot_all_undirected "$(grep -c -- ' -> ' "$O/all.dot") == $(grep -c 'dir=none' "$O/all.dot")"
expect_grep explain.dot_all_given 'label="ps\\n(given)"' "$O/all.dot"
# --all works on a task that cannot be planned, plain graph reports the diagnosis
expect_status explain.dot_all_broken 0 "$NUTC" graph $D/diag.nut -t under --all
expect_status explain.dot_broken 1 "$NUTC" graph $D/diag.nut -t under
# --svg through Graphviz, to a file and to standard output
rm -f "$O/loop.svg"
expect_status explain.svg_file 0 "$NUTC" graph $D/resistor.nut -t loop --svg -o "$O/loop.svg"
expect_grep explain.svg_is_svg '<svg' "$O/loop.svg"
"$NUTC" graph $D/resistor.nut -t loop --svg >"$O/loop2.svg"
expect_grep explain.svg_stdout '</svg>' "$O/loop2.svg"
# ... and a clear message when dot is missing
expect_status explain.svg_without_dot 1 env PATH=/nonexistent "$NUTC" graph $D/resistor.nut -t loop --svg
expect_grep explain.svg_without_dot_msg "'dot' is not installed" "$TEST_OUT/last.err"
