# Every code example in docs/*.md, extracted and run.
#
#  ```nut      a complete file.  A first line "// file: NAME.nut" saves it
#              under that name (later examples may `use` it); otherwise it is
#              DOC_N.nut.  An example without a task must pass `nutc check`;
#              each task of an example is run with `nutc run` and must
#              succeed, unless a console example below runs it.
#  ```console  "$ nutc ARGS" on the first line, then what it prints (standard
#              output and error together).  The command runs in the directory
#              of the extracted files; its output must match line by line: a
#              number in the text must equal the actual one rounded to the
#              digits shown, other text exactly, and a line "..." stands for
#              any number of lines.
#
# EXTRACT_ONLY=DIR sh tests/e2e/docs.sh   only writes the files into DIR
#                                         (docs/fig/make.sh renders from them).
. tests/lib.sh
DIR=${EXTRACT_ONLY:-$TEST_OUT/docs}
rm -rf "$DIR"; mkdir -p "$DIR"

awk -v dir="$DIR" '
  FNR == 1 { doc = FILENAME; sub(/.*\//, "", doc); sub(/\.md$/, "", doc) }
  !inb && /^```nut[ \t]*$/ { inb = "nut"; start = FNR; n = 0; next }
  !inb && /^```console[ \t]*$/ { inb = "console"; start = FNR; n = 0; next }
  !inb && /^```/ { inb = "other"; next }
  inb && /^```[ \t]*$/ {
    if (inb == "nut") {
      name = ""
      if (line[1] ~ /^\/\/ file: [A-Za-z0-9_.-]+\.nut[ \t]*$/) { name = line[1]; sub(/^\/\/ file: /, "", name); sub(/[ \t]*$/, "", name) }
      else name = doc "_" start ".nut"
      tasks = ""
      for (i = 1; i <= n; i++) {
        print line[i] > (dir "/" name)
        if (match(line[i], /^[ \t]*task[ \t]+[A-Za-z_][A-Za-z0-9_]*/)) {
          t = substr(line[i], RSTART, RLENGTH); sub(/^[ \t]*task[ \t]+/, "", t); tasks = tasks " " t
        }
      }
      close(dir "/" name)
      print "nut " doc ".md:" start " " name tasks > (dir "/MANIFEST")
    } else if (inb == "console") {
      k++
      cmd = line[1]
      if (cmd !~ /^\$ nutc /) { print "bad " doc ".md:" start " a console example starts with \"$ nutc\"" > (dir "/MANIFEST") }
      else {
        sub(/^\$ nutc /, "", cmd)
        f = dir "/console_" k ".txt"
        printf "" > f
        for (i = 2; i <= n; i++) print line[i] > f
        close(f)
        print "console " doc ".md:" start " " k " " cmd > (dir "/MANIFEST")
      }
    }
    inb = ""; next
  }
  inb { line[++n] = $0 }
' docs/*.md
[ -n "$EXTRACT_ONLY" ] && exit 0
M="$DIR/MANIFEST"
if [ ! -s "$M" ]; then echo "FAIL docs.extract: no examples found in docs/"; exit 0; fi

# the tasks a console example runs ("run FILE -t TASK", "plan FILE -t TASK" ...)
covered() {  # covered FILE TASK
  grep '^console ' "$M" | awk -v f="$1" -v t="$2" '{ hasf = 0; hast = 0; any = 0
       for (i = 5; i <= NF; i++) if ($i == f) hasf = 1
       for (i = 5; i < NF; i++) if ($i == "-t") { any = 1; if ($(i + 1) == t) hast = 1 }
       if (hasf && (hast || !any)) ok = 1 } END { exit !ok }'
}

# match_output EXPECTED ACTUAL: line by line, numbers to the digits shown, "..." skips lines
match_output() {
  awk -v want="$1" '
    function numtok(s) { return match(s, /[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?/) }
    # half a unit in the last place of the number as written
    function halfulp(s,   m, e, d, p) {
      m = s; e = 0
      if (match(m, /[eE][-+]?[0-9]+$/)) { e = substr(m, RSTART + 1) + 0; m = substr(m, 1, RSTART - 1) }
      d = 0; p = index(m, ".")
      if (p) d = length(m) - p
      return 0.5 * 10 ^ (e - d)
    }
    function same(w, a,   tw, ta, x, y) {
      while (1) {
        if (!numtok(w)) return w == a
        tw = substr(w, RSTART, RLENGTH); x = RSTART
        if (!numtok(a)) return 0
        ta = substr(a, RSTART, RLENGTH); y = RSTART
        if (substr(w, 1, x - 1) != substr(a, 1, y - 1)) return 0
        d = (tw + 0) - (ta + 0); if (d < 0) d = -d
        if (d > halfulp(tw) * (1 + 1e-12)) return 0
        w = substr(w, x + length(tw)); a = substr(a, y + length(ta))
      }
    }
    BEGIN { n = 0; while ((getline l < want) > 0) W[++n] = l }
    { A[++m] = $0 }
    END {
      j = 1
      for (i = 1; i <= n; i++) {
        if (W[i] == "...") {
          if (i == n) exit 0
          while (j <= m && !same(W[i + 1], A[j])) j++
          if (j > m) { print "no line matches: " W[i + 1]; exit 1 }
          continue
        }
        if (j > m) { print "missing: " W[i]; exit 1 }
        if (!same(W[i], A[j])) { printf "line %d: want: %s\n        got:  %s\n", j, W[i], A[j]; exit 1 }
        j++
      }
      if (j <= m) { print "extra: " A[j]; exit 1 }
    }' "$2"
}

nex=0
while read -r kind where rest; do
  case $kind in
  bad) echo "FAIL docs.$where: $rest" ;;
  nut)
    set -- $rest; file=$1; shift
    nex=$((nex + 1))
    if [ $# -eq 0 ]; then
      if (cd "$DIR" && "$NUTC" check "$file") >"$DIR/out" 2>&1; then echo "PASS docs.check_$where"
      else echo "FAIL docs.check_$where: nutc check $file"; head -5 "$DIR/out"; fi
    fi
    for t in "$@"; do
      covered "$file" "$t" && continue
      if (cd "$DIR" && "$NUTC" run "$file" -t "$t") >"$DIR/out" 2>&1; then echo "PASS docs.run_${where}_$t"
      else echo "FAIL docs.run_${where}_$t: nutc run $file -t $t"; tail -5 "$DIR/out"; fi
    done ;;
  console)
    set -- $rest; k=$1; shift
    (cd "$DIR" && eval "\"\$NUTC\" $*") >"$DIR/console_$k.out" 2>&1
    if match_output "$DIR/console_$k.txt" "$DIR/console_$k.out" >"$DIR/console_$k.diff"; then echo "PASS docs.console_$where"
    else echo "FAIL docs.console_$where: nutc $*"; sed 's/^/    /' "$DIR/console_$k.diff"; fi ;;
  esac
done <"$M"
expect_true docs.examples_found "$nex > 0"

# the tutorial's figures are what nutc draws now (docs/fig/make.sh renders them)
if [ -f docs/fig/FIGURES ]; then
  grep -v '^#' docs/fig/FIGURES | while read -r name file task all; do
    [ -n "$name" ] || continue
    (cd "$DIR" && "$NUTC" graph "$file" -t "$task" $all) >"$DIR/fig.dot" 2>&1
    if cmp -s "$DIR/fig.dot" "docs/fig/$name.dot" && grep -q '</svg>' "docs/fig/$name.svg" 2>/dev/null; then
      echo "PASS docs.figure_$name"
    else
      echo "FAIL docs.figure_$name: docs/fig/$name.svg is not what nutc draws now (sh docs/fig/make.sh)"
    fi
  done
fi

# cli.md and the man page name every command and option nutc --help names
"$NUTC" --help >"$DIR/help.txt"
for word in check plan graph emit build run --why --all --svg --units=strict --units=off -o -t -p --t1 --dt --method --rtol --atol --plot --stats --params \
            NUTPATH NUTC_HOME CC NUTC_SIM_CFLAGS; do
  grep -q -- "$word" "$DIR/help.txt" || { echo "FAIL docs.help_names_$word: nutc --help does not mention it"; continue; }
  for doc in docs/cli.md docs/nutc.1; do
    w=$word; [ "$doc" = docs/nutc.1 ] && w=$(printf '%s' "$word" | sed 's/-/\\\\-/g')
    if grep -q -- "$w" "$doc"; then echo "PASS docs.$(basename $doc)_names_$word"
    else echo "FAIL docs.$(basename $doc)_names_$word: not documented in $doc"; fi
  done
done
if command -v groff >/dev/null 2>&1; then
  groff -man -Tutf8 -ww -z docs/nutc.1 >"$DIR/groff.out" 2>&1
  if [ -s "$DIR/groff.out" ]; then echo "FAIL docs.man_page_renders: $(head -3 "$DIR/groff.out")"; else echo "PASS docs.man_page_renders"; fi
fi
