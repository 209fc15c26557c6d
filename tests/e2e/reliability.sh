# Reliability: a cache that never serves a wrong result, builds that leave
# nothing behind, C methods checked before cc, simulators that die with nutc,
# whole result files.  Each case is one of issue 13's findings.
. tests/lib.sh
D=tests/e2e/reliability
O=$TEST_OUT/reliability
rm -rf "$O"; mkdir -p "$O"
case $NUTC in /*) N=$NUTC ;; *) N=$(pwd)/$NUTC ;; esac
C=$O/cache
export NUTC_CACHE="$C"

# leftovers DIR: files and directories in DIR other than cache entries (NAME, NAME.sum, cc-*.version)
leftovers() { ls -A "$1" 2>/dev/null | grep -v -e '^cc-.*\.version$' -e '\.sum$' -e '^[A-Za-z_][A-Za-z0-9_]*-[0-9a-f]\{16\}$' | wc -l; }

# ---- the cache: an entry is run only when it is whole ----------------------------------------
printf 'class A { param k = 3; var x, y; rel y = k*x; }\ntask t on A { given x = 7; find y; static; }\n' >"$O/lin.nut"
"$N" run "$O/lin.nut" >"$O/lin1.csv" 2>"$O/lin1.err"
expect_near cache.first_run "$(csv_get "$O/lin1.csv" y)" 21 0
entry=$(ls "$C" | grep '^t-[0-9a-f]*$')
expect_true cache.one_entry "$(echo "$entry" | grep -c .) == 1 && $(ls "$C" | grep -c '^t-.*\.sum$') == 1"
# truncated to 0 bytes (it was run by the shell: exit 0, no output)
: >"$C/$entry"
"$N" run "$O/lin.nut" >"$O/lin2.csv" 2>"$O/lin2.err"; s=$?
expect_true cache.truncated_rebuilt "$s == 0"
expect_near cache.truncated_result "$(csv_get "$O/lin2.csv" y)" 21 0
# 100 random bytes in its place, the same size as before or not
head -c 100 /dev/urandom >"$C/$entry"; chmod 755 "$C/$entry"
"$N" run "$O/lin.nut" >"$O/lin3.csv" 2>"$O/lin3.err"; s=$?
expect_true cache.random_bytes_rebuilt "$s == 0"
expect_near cache.random_bytes_result "$(csv_get "$O/lin3.csv" y)" 21 0
sz=$(wc -c <"$C/$entry")
head -c "$sz" /dev/urandom >"$C/$entry"
"$N" run "$O/lin.nut" >"$O/lin4.csv" 2>"$O/lin4.err"
expect_near cache.same_size_garbage_rebuilt "$(csv_get "$O/lin4.csv" y)" 21 0
# whole but not executable: the exec fails, the entry is built again
chmod 644 "$C/$entry"
"$N" run "$O/lin.nut" >"$O/lin5.csv" 2>"$O/lin5.err"; s=$?
expect_true cache.exec_failure_rebuilt "$s == 0 && $([ -x "$C/$entry" ] && echo 1 || echo 0) == 1"
expect_near cache.exec_failure_result "$(csv_get "$O/lin5.csv" y)" 21 0
# a header the C method includes is part of the key (cc -MD)
mkdir -p "$O/gain"; cp $D/gain.nut $D/gain.c "$O/gain/"
echo '#define GAIN 2.0' >"$O/gain/gain.h"
"$N" run "$O/gain/gain.nut" >"$O/gain1.csv" 2>"$O/gain1.err"
expect_near cache.header_before "$(csv_get "$O/gain1.csv" y)" 3 0
echo '#define GAIN 3.0' >"$O/gain/gain.h"
"$N" run "$O/gain/gain.nut" >"$O/gain2.csv" 2>"$O/gain2.err"
expect_near cache.header_changed "$(csv_get "$O/gain2.csv" y)" 4.5 0
# the compiler's version is part of the key: a wrapper whose --version changes
cat >"$O/mycc" <<'CC'
#!/bin/sh
case "$*" in *--version*) echo "mycc $MYCC_VERSION"; exit 0 ;; esac
echo "$*" >>"$MYCC_LOG"
exec cc "$@"
CC
chmod 755 "$O/mycc"
export MYCC_LOG="$O/mycc.log"
: >"$MYCC_LOG"
CC="$O/mycc" MYCC_VERSION=1 "$N" run "$O/lin.nut" >"$O/cc1.csv" 2>"$O/cc1.err"
n1=$(wc -l <"$MYCC_LOG")
CC="$O/mycc" MYCC_VERSION=1 "$N" run "$O/lin.nut" >"$O/cc2.csv" 2>"$O/cc2.err"
n2=$(wc -l <"$MYCC_LOG")
rm -f "$C"/cc-*.version   # the version is asked once per compiler binary; a new one is asked again
CC="$O/mycc" MYCC_VERSION=2 "$N" run "$O/lin.nut" >"$O/cc3.csv" 2>"$O/cc3.err"
n3=$(wc -l <"$MYCC_LOG")
expect_true cache.cc_version_key "$n1 > 0 && $n2 == $n1 && $n3 > $n2"
expect_near cache.cc_version_result "$(csv_get "$O/cc3.csv" y)" 21 0
# a valid 240-character task name runs, with the cache and without
long=$(awk 'BEGIN { for (i = 0; i < 240; i++) printf "t"; }')
printf 'class A { var x, y; rel y = 2*x; }\ntask %s on A { given x = 4; find y; static; }\n' "$long" >"$O/long.nut"
"$N" run "$O/long.nut" >"$O/long1.csv" 2>"$O/long1.err"
expect_near cache.long_task_name "$(csv_get "$O/long1.csv" y)" 8 0
NUTC_CACHE=off "$N" run "$O/long.nut" >"$O/long2.csv" 2>"$O/long2.err"
expect_near cache.long_task_name_no_cache "$(csv_get "$O/long2.csv" y)" 8 0
expect_true cache.no_leftovers "$(leftovers "$C") == 0"

# ---- failed and killed builds leave nothing ----------------------------------------------------
mkdir -p "$O/bad" "$O/tmp"
printf 'class A { var u, y; rel u -> y { broken }; }\ntask t on A { given u = 1; find y; static; }\n' >"$O/bad/bad.nut"
printf 'int broken(double u, double *y) { *y = u +; return 0; }\n' >"$O/bad/bad.c"
"$N" run "$O/bad/bad.nut" >"$O/bad1.out" 2>"$O/bad1.err"; s=$?
expect_true build.c_error_fails "$s == 1"
expect_grep build.c_error_in_user_file 'bad.c:1:.*error' "$O/bad1.err"
expect_true build.failed_leaves_nothing "$(leftovers "$C") == 0"
NUTC_CACHE=off TMPDIR="$O/tmp" "$N" run "$O/bad/bad.nut" >"$O/bad2.out" 2>"$O/bad2.err"
expect_true build.failed_no_cache_leaves_nothing "$(ls -A "$O/tmp" | wc -l) == 0"
# a compiler that takes its time: nutc killed while it runs
cat >"$O/slowcc" <<'CC'
#!/bin/sh
case "$*" in *--version*) exec cc "$@" ;; esac
touch "$SLOWCC_MARK"
sleep 30
exec cc "$@"
CC
chmod 755 "$O/slowcc"
killed_build() {  # killed_build NAME SIGNAL: nutc run killed during the build
  export SLOWCC_MARK="$O/$1.mark"
  rm -f "$SLOWCC_MARK"
  # (perl: a shell starts a background job with SIGINT ignored)
  CC="$O/slowcc" perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV' "$N" run "$O/lin.nut" >"$O/$1.out" 2>"$O/$1.err" &
  pid=$!
  i=0; while [ ! -f "$SLOWCC_MARK" ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
  kill -"$2" $pid; wait $pid 2>/dev/null
  sleep 0.3
}
printf 'class A { param k = 3; var x, y; rel y = k*x + 0*x*x; }\ntask t on A { given x = 7; find y; static; }\n' >"$O/lin.nut"
for sig in TERM INT HUP; do
  killed_build kill_$sig $sig
  expect_true build.killed_$sig.leaves_nothing "$(leftovers "$C") == 0"
  expect_true build.killed_$sig.no_compiler_left "$(pgrep -f "$O/slowcc" | wc -l) == 0"
done
killed_build kill_KILL KILL
expect_true build.sigkill_leaves_work_dir "$(ls -A "$C" | grep -c '^tmp-') == 1"
pkill -f "$O/slowcc" 2>/dev/null   # the compiler of the nutc killed outright
"$N" run "$O/lin.nut" >"$O/after_kill.csv" 2>"$O/after_kill.err"
expect_near build.after_sigkill_runs "$(csv_get "$O/after_kill.csv" y)" 21 0
expect_true build.next_run_sweeps_it "$(leftovers "$C") == 0"

# ---- C methods: checked before cc sees them --------------------------------------------------
mkdir -p "$O/meth"
method_case() {  # method_case NAME FUNCTION WANT-MESSAGE [C-SOURCE]
  printf 'class A {\n  var a, b;\n  rel a -> b { %s };\n}\ntask t on A { given a = 1; find b; static; }\n' "$2" >"$O/meth/$1.nut"
  if [ -n "$4" ]; then printf '%s\n' "$4" >"$O/meth/$1.c"; fi
  expect_error method.$1.check "$O/meth/$1.nut:3:16: error: $3" "$N" check "$O/meth/$1.nut"
  expect_error method.$1.run "$O/meth/$1.nut:3:16: error: $3" "$N" run "$O/meth/$1.nut"
}
libc="is a name of the C library or of the simulator itself: a method's C function needs a name of its own"
method_case system system "'system' $libc"
method_case main main "'main' $libc"
method_case exp exp "'exp' $libc"
method_case fork fork "'fork' $libc"
method_case sleep sleep "'sleep' $libc"
method_case nrt nrt_newton "'nrt_newton' $libc"
method_case unknown nowhere "no C file the model uses defines the method 'nowhere' (int nowhere(double, double *)): it uses none (\`use \"file.c\";\`, or a .c file beside the .nut file)"
method_case undefined other "no C file the model uses defines the method 'other' (int other(double, double *))" \
  'int twice(double a, double *b) { *b = 2 * a; return 0; }'
method_case arity twice "$O/meth/arity.c:1 defines 'twice' with 1 parameter, but the method calls it with 2: int twice(double, double *)" \
  'int twice(double a) { return a > 0; }'
# an output taken by value: the methods' prototypes are read before the C
# file, so the C compiler refuses it (it ran, and b was whatever the stack held)
printf 'class A {\n  var a, b;\n  rel a -> b { twice };\n}\ntask t on A { given a = 1; find b; static; }\n' >"$O/meth/byvalue.nut"
printf 'int twice(double a, double b) { b = 2 * a; return b > 0 ? 0 : 1; }\n' >"$O/meth/byvalue.c"
"$N" run "$O/meth/byvalue.nut" >"$O/meth/byvalue.out" 2>"$O/meth/byvalue.err"; s=$?
expect_true method.by_value.fails "$s == 1"
expect_grep method.by_value.conflict "byvalue.c:1:5: error: conflicting types for .twice" "$O/meth/byvalue.err"
expect_grep method.by_value.declared "int twice(double, double \*);" "$O/meth/byvalue.err"
expect_true method.by_value.no_row "$(wc -c <"$O/meth/byvalue.out") == 0"
# defined in the text but compiled away: the object's symbols tell, before ld
printf 'class A {\n  var a, b;\n  rel a -> b { twice };\n}\ntask t on A { given a = 1; find b; static; }\n' >"$O/meth/ifdef.nut"
printf '#if 0\nint twice(double a, double *b) { *b = 2 * a; return 0; }\n#endif\n' >"$O/meth/ifdef.c"
expect_error method.object_symbols "$O/meth/ifdef.nut:3:16: error: no C file the model uses defines the method 'twice'" "$N" run "$O/meth/ifdef.nut"
# a C file that defines main
printf 'int twice(double a, double *b) { *b = 2 * a; return 0; }\nint main(void) { return 0; }\n' >"$O/meth/ifdef.c"
expect_error method.defines_main "nutc: error: $O/meth/ifdef.c defines 'main', a name the simulator itself defines: rename it" "$N" run "$O/meth/ifdef.nut"
# a method named like one of the generated C's own functions (it called that one, forever)
printf 'class A {\n  var a, b;\n  rel a -> b { solve };\n}\ntask t on A { given a = 1; find b; static; }\n' >"$O/meth/solve.nut"
printf 'int solve(double a, double *b) { *b = 2 * a; return 0; }\n' >"$O/meth/solve.c"
expect_error method.generated_name "$O/meth/solve.nut:3:16: error: 'solve' is a name the generated C uses for its own: a method's C function needs another" "$N" run "$O/meth/solve.nut"
# nutc never links its own output: nutc emit X.nut -o X.c beside X.nut
printf 'class A { var a, b; rel b = 2*a; }\ntask t on A { given a = 5; find b; static; }\n' >"$O/meth/own.nut"
"$N" emit "$O/meth/own.nut" -o "$O/meth/own.c"
"$N" build "$O/meth/own.nut" -o "$O/own_sim" >"$O/own.out" 2>"$O/own.err"; s=$?
expect_true method.own_output_not_linked "$s == 0"
expect_grep method.own_output_said "note: $O/meth/own.c was generated by nutc (nutc emit), so it is not linked" "$O/own.err"
"$O/own_sim" >"$O/own.csv"
expect_near method.own_output_result "$(csv_get "$O/own.csv" b)" 10 0
printf 'use "own.c";\nclass B { var a, b; rel b = 3*a; }\ntask t on B { given a = 5; find b; static; }\n' >"$O/meth/useown.nut"
expect_error method.use_own_output "$O/meth/useown.nut:1:5: error: 'own.c' was generated by nutc (nutc emit): it is no file of C methods" "$N" check "$O/meth/useown.nut"

# ---- nutc's own output ----------------------------------------------------------------------
if [ -w /dev/full ]; then
  expect_status output.plan_to_dev_full 1 sh -c "\"$N\" plan \"$O/lin.nut\" >/dev/full"
fi

# ---- result files: written whole ---------------------------------------------------------------
# eight runs at once into one output file: one whole result (they interleaved: 40 056-40 154
# lines for 40 002, rows of the wrong width, times out of order)
mkdir -p "$O/shared"
printf 'class D { var y = 1; rel der(y) = -y; }\ntask decay on D { find y; transient(t1 = 1, dt = 1e-4, method = rk4); output "shared.csv"; }\n' >"$O/shared/d.nut"
cd "$O/shared" || exit 1   # the task's output is relative to where it runs
"$N" run d.nut 2>"$O/shared0.err"   # built once, then from the cache
for i in 1 2 3 4 5 6 7 8; do "$N" run d.nut 2>"$O/shared$i.err" & done
wait
cd "$OLDPWD" || exit 1
S=$O/shared/shared.csv
expect_true output.concurrent_line_count "$(wc -l <"$S") == 10002"
expect_true output.concurrent_widths "$(awk -F, 'NF != 2' "$S" | wc -l) == 0"
expect_true output.concurrent_times_in_order "$(awk -F, 'NR > 2 && $1 <= prev { bad++ } NR > 1 { prev = $1 } END { print bad + 0 }' "$S") == 0"
expect_near output.concurrent_result "$(csv_get "$S" y -1)" "$(awk 'BEGIN { printf "%.17g", exp(-1) }')" 1e-12
expect_true output.no_temporary_files "$(ls -A "$O/shared" | grep -c '^\.nutc-') == 0"

# a value that is not finite in a transient: an error at its relation and time, the rows before kept
nonfinite() {  # nonfinite NAME EXPR: y = EXPR of x = 1 - t, which leaves its domain after t = 1
  printf 'class A {\n  var x = 1, y;\n  rel der(x) = -1;\n  rel y = %s;\n}\ntask t on A { find x, y; transient(t1 = 2, dt = 0.25, method = rk4); }\n' "$2" >"$O/$1.nut"
  "$N" run "$O/$1.nut" -o "$O/$1.csv" >"$O/$1.out" 2>"$O/$1.err"; s=$?
  expect_true nonfinite.$1.fails "$s == 1"
  expect_grep nonfinite.$1.located "^t: error: $O/$1.nut:4 (y = $2) gave a value that is not a number (.*) (at t = $3)" "$O/$1.err"
  expect_true nonfinite.$1.rows_kept "$(wc -l <"$O/$1.csv") == $4"
  expect_grep nonfinite.$1.said_kept "^t: note: the $(($4 - 1)) rows computed before it are kept in $O/$1.csv" "$O/$1.err"
  expect_true nonfinite.$1.rows_finite "$(awk -F, 'NR > 1 && ($2 !~ /^[-0-9.e+]+$/ || $3 !~ /^[-0-9.e+]+$/)' "$O/$1.csv" | wc -l) == 0"
}
nonfinite sqrt 'sqrt(x)' 1.25 6     # sqrt(0) = 0 at t = 1 is a row; t = 1.25 is not
nonfinite log 'log(x)' 1 5          # log(0) = -inf at t = 1
nonfinite div '1/x' 1 5
# an output that is itself a state: x = 1/0 cannot come from steps; the row is checked
printf 'class A { var x = 1; rel der(x) = x*x; }\ntask t on A { find x; transient(t1 = 2, dt = 0.01, method = rk4); }\n' >"$O/blowup.nut"
"$N" run "$O/blowup.nut" -o "$O/blowup.csv" >"$O/blowup.out" 2>"$O/blowup.err"; s=$?
expect_true nonfinite.blowup_fails "$s == 1"
expect_true nonfinite.blowup_rows_finite "$(awk -F, 'NR > 1 && ($2 ~ /inf|nan/)' "$O/blowup.csv" | wc -l) == 0"

# ---- nutc run's simulator dies with it --------------------------------------------------------
printf 'class D { var y = 1; rel der(y) = -y; }\ntask long on D { find y; transient(t1 = 1e9, dt = 1e-3, method = rk4); }\n' >"$O/long_run.nut"
"$N" build "$O/long_run.nut" -o "$O/long_run.sim" 2>/dev/null   # into the cache
killed_run() {  # killed_run SIG: nutc run killed; its simulator must go too, its CSV whole
  rm -f "$O/orphan_$1.csv"
  perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV' "$N" run "$O/long_run.nut" -o "$O/orphan_$1.csv" 2>"$O/orphan_$1.err" &
  pid=$!
  i=0; sim=; while [ -z "$sim" ] && [ $i -lt 100 ]; do sleep 0.05; sim=$(pgrep -P $pid); i=$((i + 1)); done
  sleep 0.3
  kill -"$1" $pid; wait $pid 2>/dev/null; st=$?
  i=0; while kill -0 "$sim" 2>/dev/null && [ $i -lt 60 ]; do sleep 0.05; i=$((i + 1)); done
  expect_true orphan.$1.simulator_gone "$([ -n "$sim" ] && ! kill -0 "$sim" 2>/dev/null && echo 1 || echo 0) == 1"
  expect_true orphan.$1.csv_whole_lines "$(awk -F, 'NF != 2 || $2 !~ /^[-0-9.e+]+$/' "$O/orphan_$1.csv" | grep -vc '^t,y$') == 0 && $(wc -l <"$O/orphan_$1.csv") > 10"
  expect_true orphan.$1.csv_ends_with_newline "$(tail -c 1 "$O/orphan_$1.csv" | od -An -c | grep -c '\\n') == 1"
}
for sig in TERM HUP INT; do
  killed_run $sig
  expect_grep orphan.$sig.said "^long: error: stopped by signal" "$O/orphan_$sig.err"
done
expect_true orphan.TERM.status "$st == 143 || $st == 128 + 1 || $st == 130"
killed_run KILL
expect_true output.no_temporary_files_after_kill "$(ls -A "$O" | grep -c '^\.nutc-') == 0"

# nutc build without the cache exits 0 after writing the simulator (it once died at exit
# cleaning its work directory from memory already given back), and the simulator is right
expect_status build.nocache.status 0 env NUTC_CACHE=off "$N" build $D/orifice.nut -t flow -o "$O/orifice_sim"
"$O/orifice_sim" >"$O/orifice.csv" 2>&1
expect_near build.nocache.result "$(csv_get "$O/orifice.csv" p2)" \
  "$(awk 'BEGIN { q = 1e-4/(0.62*1e-6); printf "%.17g", 21e6 - 870/2*q*q }')" 1e-12

# ---- limits: a table file is read only when it is a regular file within the size limit ---------
printf 't,u\n0,1\n1,2\n2,4\n' >"$O/tab.csv"
printf 'class A { var u, y = 0; rel der(y) = u; }\ntask t on A { given u = table("tab.csv"); find y; transient(t1 = 2, dt = 0.5, method = rk4); }\n' >"$O/tab.nut"
"$N" build "$O/tab.nut" -o "$O/tab_sim" 2>"$O/tab_build.err"
"$O/tab_sim" >"$O/tab.csv.out" 2>"$O/tab.err"; s=$?
expect_true table.status "$s == 0"   # under make sanitize: LeakSanitizer found push_row's arrays never freed
# y = integral of the piecewise linear u: 0.5 + 1.5 + 3 = ... at t = 2: int_0^1 (1 + t) + int_1^2 (2 + 2(t-1)) = 1.5 + 3
expect_near table.reads "$(csv_get "$O/tab.csv.out" y -1)" 4.5 1e-12
mv "$O/tab.csv" "$O/tab.csv.keep"
ln -s /dev/zero "$O/tab.csv"   # after the build: the simulator refuses it (it once grew 2.9 GB in 12 s)
"$O/tab_sim" >"$O/tab_dev.out" 2>"$O/tab_dev.err"; s=$?
expect_true table.device_refused "$s == 1"
expect_grep table.device_said "^t: error: .*tab.csv: not a regular file" "$O/tab_dev.err"
rm -f "$O/tab.csv"; truncate -s 1073741825 "$O/tab.csv"   # sparse: no disk spent
"$O/tab_sim" >"$O/tab_big.out" 2>"$O/tab_big.err"; s=$?
expect_true table.too_big_refused "$s == 1"
expect_grep table.too_big_said "tab.csv: 1073741825 bytes, more than a table may have (1073741824)" "$O/tab_big.err"
expect_error table.too_big_located "$O/tab.nut:2:31: error: table file '$O/tab.csv' has 1073741825 bytes, more than a table may have (1073741824)" "$N" check "$O/tab.nut"
rm -f "$O/tab.csv"

# ---- what the command line says ---------------------------------------------------------------
printf 'class A { var x, y; rel y = 2*x; }\ntask up on A { given x = 1; find y; static; }\ntask down on A { given y = 1; find x; static; }\n' >"$O/two.nut"
printf 'class B { var x, y; rel y = 3*x; }\n' >"$O/other.nut"
"$N" check "$O/two.nut" "$O/other.nut" >"$O/check2.out" 2>&1
expect_grep cli.check_names_every_file "^$O/two.nut, $O/other.nut: 2 classes, 2 tasks: ok$" "$O/check2.out"
expect_error cli.no_such_task_lists_tasks "nutc: error: no task 'sideways' in $O/two.nut; its tasks: up, down" "$N" run "$O/two.nut" -t sideways
# nutc --help names every variable of docs/cli.md's Environment table, and --t0
"$N" --help >"$O/help.out" 2>&1
for v in $(sed -n '/^## Environment/,$p' docs/cli.md | grep -o '^| `[A-Z_]*`' | tr -d '|` '); do
  expect_grep cli.help_names_$v "$v" "$O/help.out"
done
expect_grep cli.help_names_t0 "--t0" "$O/help.out"

# ---- the simulator's --help says what it does ----------------------------------------------------
# --jacobian auto: --help names the linear solver --stats then reports (it said band, then used dense)
printf 'class M { param k = 1; var x = 1, v = 0; rel der(x) = v; rel der(v) = -k*x - 0.1*v; }\ntask osc on M { find x; transient(t1 = 1, dt = 0.1, method = cvode); }\n' >"$O/osc.nut"
awk 'BEGIN { printf "class C {\n  var x[40] = 1;\n  rel der(x[1]) = -2*x[1] + x[2];\n  for i in 2 .. 39 { rel der(x[i]) = x[i-1] - 2*x[i] + x[i+1]; }\n  rel der(x[40]) = x[39] - 2*x[40];\n}\ntask chain on C { find x[1]; transient(t1 = 0.1, dt = 0.05, method = cvode); }\n" }' >"$O/chain.nut"
for t in osc chain; do
  "$N" run "$O/$t.nut" --help >"$O/$t.help" 2>&1
  "$N" run "$O/$t.nut" --stats >/dev/null 2>"$O/$t.stats"
  said=$(sed -n 's/.*(auto: \([a-z]*\) for this model).*/\1/p' "$O/$t.help")
  used=$(awk '$1 == "linear" && $2 == "solver" { print $3 }' "$O/$t.stats")
  expect_true help.jacobian_auto_$t "\"$said\" == \"$used\" && \"$said\" != \"\""
done
# a 2x2 system is dense, the chain's tridiagonal Jacobian a band (half bandwidths 1)
expect_grep help.jacobian_small_dense "(auto: dense for this model)" "$O/osc.help"
expect_grep help.jacobian_chain_band "(auto: band for this model)" "$O/chain.help"
expect_grep help.method_twolevel "--method M       rk4 | dopri5 | cvode | twolevel" "$O/osc.help"
expect_grep help.dt_twolevel "--dt X           step of rk4 and twolevel's coupling step" "$O/osc.help"

# ---- a task's plot goes where docs/language.md says ---------------------------------------------
mkdir -p "$O/plotdir"
printf 'class D { var y = 1; rel der(y) = -y; }\ntask decay on D { find y; plot y; transient(t1 = 1, dt = 0.1, method = rk4); }\n' >"$O/plotdir/p.nut"
(cd "$O/plotdir" && "$N" run p.nut >stdout.csv 2>p1.err && "$N" run p.nut -o r.csv 2>p2.err)
expect_true plot.stdout_task_svg "$([ -s "$O/plotdir/decay.svg" ] && echo 1 || echo 0) == 1"
expect_true plot.beside_output "$([ -s "$O/plotdir/r.svg" ] && echo 1 || echo 0) == 1"

# ---- rows on a terminal: no progress bar drawn into them (script(1) gives the terminal) -----------
if command -v script >/dev/null 2>&1; then
  printf 'class A { var x = 1; rel der(x) = -1e-7; }\ntask slow on A { find x; transient(t1 = 2e5, dt = 1, method = rk4); }\n' >"$O/slow.nut"
  "$N" build "$O/slow.nut" -o "$O/slow" 2>/dev/null
  script -qc "$O/slow" /dev/null >"$O/slow_tty.out" 2>&1
  expect_true tty.no_bar_in_rows "$(grep -c '\[[# ]*\] *[0-9]*%' "$O/slow_tty.out") == 0 && $(grep -c '^2000[0-9][0-9],' "$O/slow_tty.out") > 0"
  script -qc "$O/slow --t1 5e5 -o $O/slow.csv" /dev/null >"$O/slow_file.out" 2>&1
  expect_true tty.bar_when_rows_go_to_a_file "$(grep -c '\[[# ]*\] *[0-9]*%' "$O/slow_file.out") > 0"
  # the header on standard output and an error on standard error: each on a line of its own
  printf 'class A { param k = -1; var x, y; rel y = sqrt(k*x); }\ntask t on A { given x = 1; find y; static; }\n' >"$O/ttyerr.nut"
  script -qc "$N run $O/ttyerr.nut" /dev/null >"$O/ttyerr.out" 2>&1
  expect_true tty.header_own_line "$(tr -d '\r' <"$O/ttyerr.out" | grep -c '^y$') == 1"
  expect_true tty.error_own_line "$(tr -d '\r' <"$O/ttyerr.out" | grep -c '^t: error: ')  == 1"
fi

# ---- names a user misspells: did you mean; --why of a parameter ------------------------------------
printf 'class A { param k = 3, b = 2*k; var x, y; rel y = b*x; }\ntask flow on A(k = 5) { given x = 7; find y; static; }\ntask other on A { given x = 1; find y; static; }\n' >"$O/names.nut"
expect_error names.task_did_you_mean "nutc: error: no task 'flwo' in $O/names.nut; did you mean 'flow'?; its tasks: flow, other" "$N" run "$O/names.nut" -t flwo
expect_error names.why_variable_did_you_mean "nutc: error: task 'flow' (class A) has no variable 'yy'; did you mean 'y'?" "$N" plan "$O/names.nut" -t flow --why yy
"$N" plan "$O/names.nut" -t flow --why k >"$O/why_k.out" 2>&1; s=$?
expect_true names.why_param_status "$s == 0"
expect_grep names.why_param_is_one "^'k' is a parameter ($O/names.nut:1), not a variable" "$O/why_k.out"
expect_grep names.why_param_value "^  value: 5$" "$O/why_k.out"   # the task's modification, not the default 3
expect_grep names.why_param_from "^  from:  $O/names.nut:2 (a modification" "$O/why_k.out"
"$N" plan "$O/names.nut" -t other --why b >"$O/why_b.out" 2>&1
expect_grep names.why_derived_param "^  value: 2 \* k (computed from other parameters" "$O/why_b.out"
expect_grep names.why_derived_from "^  from:  $O/names.nut:1 (the default in its declaration)" "$O/why_b.out"
