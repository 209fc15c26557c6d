#!/bin/sh
# layers.sh — the one-way layering of nutc, checked on the objects.
#
# docs/architecture.md ("## The order of the files") lists every .c file of
# compiler/ and runtime/, one a line, lowest first.  A file may use what the
# files above it in its directory's list define, never what a file at or
# below it defines: so the defined and undefined symbols of the objects
# (nm) must point one way.  A .c file missing from the list, or a listed
# one that does not exist, is an error too (a newcomer adds its file there).
#
# Usage: sh scripts/layers.sh [ROOT [BUILD]]
#   ROOT   the tree (docs/architecture.md, compiler/, runtime/); default .
#   BUILD  where the objects are (BUILD/compiler/*.o ...); default ROOT/build
#   LAYER_DIRS  the directories checked; default "compiler runtime"
# Prints one line per problem ("error: ..."), or one "ok: ..." line; exit
# status 0 when the layering holds, 1 when not, 2 when it cannot check.
ROOT=${1:-.}
BUILD=${2:-$ROOT/build}
DIRS=${LAYER_DIRS:-compiler runtime}
DOC=$ROOT/docs/architecture.md
[ -f "$DOC" ] || { echo "error: no $DOC"; exit 2; }
command -v nm >/dev/null 2>&1 || { echo "error: nm not found (binutils)"; exit 2; }

tmp=${TMPDIR:-/tmp}/layers.$$
trap 'rm -f "$tmp"' EXIT INT TERM
: >"$tmp"

# the order: "* `compiler/util.c` — ..." lines of the section, in order
awk '/^## / { on = ($0 ~ /^## The order of the files/); next }
     on && match($0, /^[*-] `[A-Za-z0-9_]+\/[A-Za-z0-9_]+\.c`/) {
       f = substr($0, 4, RLENGTH - 4); print "L", f }' "$DOC" >>"$tmp"

objs=""
for d in $DIRS; do
  for c in "$ROOT/$d"/*.c; do
    [ -f "$c" ] || continue
    f=$d/$(basename "$c")
    echo "F $f" >>"$tmp"
    o=$BUILD/$d/$(basename "$c" .c).o
    if [ -f "$o" ]; then objs="$objs $o"; else echo "N $f" >>"$tmp"; fi
  done
done
# one nm for all the objects (an nm that loads plugins takes 0.1 s to start):
# POSIX format with the object first, "BUILD/DIR/NAME.o: name type [value size]",
# the file DIR/NAME.c; U (and weak w/v) = used, others defined
[ -n "$objs" ] && nm -P -g -A $objs | awk '{ o = $1; sub(/:$/, "", o); n = split(o, p, "/"); f = p[n - 1] "/" p[n]; sub(/[.]o$/, ".c", f) }
  $3 == "U" || $3 == "w" || $3 == "v" { print "U", f, $2; next }
  { print "D", f, $2 }' >>"$tmp"

awk -v dirs="$DIRS" -v doc="docs/architecture.md" '
  function dir(f) { sub(/\/.*/, "", f); return f }
  function base(f) { sub(/.*\//, "", f); return f }
  BEGIN { n = split(dirs, ds, " "); for (i = 1; i <= n; i++) checked[ds[i]] = 1 }
  $1 == "L" { if ($2 in rank) { print "error: " $2 " is listed twice in " doc "'"'"'s order"; bad = 1; next }
              d = dir($2); rank[$2] = ++count[d]; listed[$2] = 1; next }
  $1 == "F" { exists[$2] = 1; nfiles[dir($2)]++; next }
  $1 == "N" { print "error: " $2 " has no object in the build; run make first"; bad = 1; next }
  $1 == "D" { if (!($3 in def)) def[$3] = $2; next }
  $1 == "U" { nu++; uf[nu] = $2; us[nu] = $3; next }
  END {
    for (f in exists)
      if (!(f in listed)) {
        print "error: " f " is not in " doc "'"'"'s order (## The order of the files): add the line"
        print "  * `" f "` — what it holds"
        print "  to the " dir(f) " list, below every file that uses it and above every file it uses"
        bad = 1
      }
    for (f in listed)
      if (dir(f) in checked && !(f in exists)) { print "error: " doc " lists " f ", which does not exist"; bad = 1 }
    for (i = 1; i <= nu; i++) {
      f = uf[i]; s = us[i]
      if (!(s in def) || def[s] == f || !(f in rank) || !(def[s] in rank)) continue
      g = def[s]
      if (rank[g] >= rank[f]) {
        key = f " " g
        if (!(key in seen)) { order[++np] = key; seen[key] = "" }
        seen[key] = seen[key] " " s
      }
    }
    for (k = 1; k <= np; k++) {
      split(order[k], fg, " ")
      printf "error: %s uses%s of %s, which stands at or above it in %s'"'"'s order (%s is number %d of %s, %s number %d): move the code, or the file in the order\n",
             fg[1], seen[order[k]], fg[2], doc, base(fg[1]), rank[fg[1]], dir(fg[1]), base(fg[2]), rank[fg[2]]
      bad = 1
    }
    if (bad) exit 1
    msg = ""
    for (i = 1; i <= n; i++) msg = msg (i > 1 ? ", " : "") nfiles[ds[i]] + 0 " files of " ds[i]
    print "ok: " msg " each use only the files below them in " doc "'"'"'s order"
  }' "$tmp"
