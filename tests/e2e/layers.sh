# The one-way layering (docs/architecture.md, "The order of the files"):
#  - the real tree: every compiler/ and runtime/ file listed, no object
#    using a symbol of a file at or above its place (scripts/layers.sh, nm);
#  - the check itself, on a tree of its own built here: a deliberate
#    back-call from a low file into a high one fails and names both files
#    and the symbol; the same pair without it passes; a .c file missing
#    from the list fails and says where to add it; a listed file that does
#    not exist fails.
. tests/lib.sh
O=$TEST_OUT/layers
rm -rf "$O"; mkdir -p "$O"
BUILD=${NUTC_BUILD:-build}

# ---- the tree itself -------------------------------------------------------------
sh scripts/layers.sh . "$BUILD" >"$O/tree.out" 2>&1; st=$?
if [ "$st" -eq 0 ]; then echo "PASS layers.tree"; else echo "FAIL layers.tree: status $st"; cat "$O/tree.out"; fi
expect_grep layers.tree_both_dirs "files of compiler, [0-9]* files of runtime" "$O/tree.out"
# the list names every .c file once (so the check above saw them all)
n_src=$(ls compiler/*.c runtime/*.c | wc -l)
n_list=$(grep -c '^\* `\(compiler\|runtime\)/[a-z_0-9]*\.c`' docs/architecture.md)
expect_true layers.list_complete "$n_src == $n_list && $n_src > 20"

# ---- the check, on a tree of two files ------------------------------------------------
# mini ORDER...: docs/architecture.md listing compiler/ files in that order
mini() {
  rm -rf "$O/mini"; mkdir -p "$O/mini/docs" "$O/mini/compiler" "$O/mini/build/compiler"
  { echo "# mini"; echo; echo "## The order of the files"; echo
    for f in "$@"; do echo "* \`compiler/$f\` — a file"; done
    echo; echo "## After"; echo; echo "* \`compiler/after.c\` — not in the order section"; } >"$O/mini/docs/architecture.md"
}
# src NAME CODE: compiler/NAME.c, compiled into the mini build
src() {
  printf '%s\n' "$2" >"$O/mini/compiler/$1.c"
  ${CC:-cc} -c -o "$O/mini/build/compiler/$1.o" "$O/mini/compiler/$1.c"
}
check_mini() { LAYER_DIRS=compiler sh scripts/layers.sh "$O/mini" >"$O/mini.out" 2>&1; echo $?; }

# low.c calls up into high.c: a circle (high.c uses low.c)
mini low.c high.c
src low  'int high_fn(int); int low_fn(int x) { return x > 0 ? high_fn(x - 1) : 0; }'
src high 'int low_fn(int); int high_fn(int x) { return low_fn(x) + 1; }'
st=$(check_mini)
expect_true layers.backcall_fails "$st == 1"
expect_grep layers.backcall_named "^error: compiler/low.c uses high_fn of compiler/high.c, which stands at or above it" "$O/mini.out"
if grep -q 'compiler/high.c uses' "$O/mini.out"; then echo "FAIL layers.downcall_allowed: high.c's call down reported"; cat "$O/mini.out"
else echo "PASS layers.downcall_allowed"; fi

# the same pair, one way only: passes
src low 'int low_fn(int x) { return x > 0 ? x - 1 : 0; }'
st=$(check_mini)
expect_true layers.oneway_passes "$st == 0"
expect_grep layers.oneway_ok "^ok: 2 files of compiler" "$O/mini.out"

# the order reversed: now high.c's call of low_fn is the back-call
mini high.c low.c
src low  'int low_fn(int x) { return x > 0 ? x - 1 : 0; }'
src high 'int low_fn(int); int high_fn(int x) { return low_fn(x) + 1; }'
st=$(check_mini)
expect_true layers.order_from_doc "$st == 1"
expect_grep layers.order_from_doc_msg "compiler/high.c uses low_fn of compiler/low.c" "$O/mini.out"

# a newcomer's file not in the list
mini low.c high.c
src low  'int low_fn(int x) { return x > 0 ? x - 1 : 0; }'
src high 'int low_fn(int); int high_fn(int x) { return low_fn(x) + 1; }'
src newcomer 'int newcomer_fn(void) { return 7; }'
st=$(check_mini)
expect_true layers.unlisted_fails "$st == 1"
expect_grep layers.unlisted_named "^error: compiler/newcomer.c is not in docs/architecture.md's order" "$O/mini.out"
expect_grep layers.unlisted_how "add the line" "$O/mini.out"

# a listed file that is not there
mini low.c gone.c high.c
src low  'int low_fn(int x) { return x > 0 ? x - 1 : 0; }'
src high 'int low_fn(int); int high_fn(int x) { return low_fn(x) + 1; }'
st=$(check_mini)
expect_true layers.stale_fails "$st == 1"
expect_grep layers.stale_named "lists compiler/gone.c, which does not exist" "$O/mini.out"
