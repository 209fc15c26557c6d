#!/bin/sh
# Writes docs/classes.md, the reference of the knowledge base, from the class
# files themselves: for every file its header comment, for every class its
# doc comment (///), supers, ports (with the inherited ones), parameters with
# their defaults and descriptions (unit; source), variables, components,
# functions and relations as written.  Run from anywhere:
#   sh scripts/classes-doc.sh            rewrites docs/classes.md
#   sh scripts/classes-doc.sh -          prints it instead
# tests/e2e/classes.sh checks that docs/classes.md is what this script writes.
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$ROOT/docs/classes.md}
cd "$ROOT" || exit 2
FILES="classes/ports.nut classes/liquids.nut classes/mechanics.nut classes/hydraulics.nut classes/electrics.nut classes/signals.nut"
for f in classes/*.nut; do
  case " $FILES " in *" $f "*) ;; *) FILES="$FILES $f" ;; esac
done

generate() {
awk '
# ---- scanning: statements (up to ; outside strings, parentheses and method braces) and blocks
function flush_doc() { pend = "" }
function strip(s) { sub(/^[ \t\n]+/, "", s); sub(/[ \t\n]+$/, "", s); gsub(/[ \t\n]+/, " ", s); return s }
# split s at top-level commas into parts[1..n]
function split_top(s, parts,    n, i, c, depth, q, cur) {
  n = 0; depth = 0; q = 0; cur = ""
  for (i = 1; i <= length(s); i++) {
    c = substr(s, i, 1)
    if (q) { cur = cur c; if (c == "\\") { i++; cur = cur substr(s, i, 1) } else if (c == "\"") q = 0; continue }
    if (c == "\"") { q = 1; cur = cur c; continue }
    if (c == "(" || c == "[") depth++
    if (c == ")" || c == "]") depth--
    if (c == "," && depth == 0) { parts[++n] = strip(cur); cur = ""; continue }
    cur = cur c
  }
  if (strip(cur) != "") parts[++n] = strip(cur)
  return n
}
# the trailing description string of a declarator (removed from d via DESC_REST)
function take_desc(d,    m) {
  DESC_REST = d
  if (match(d, /"([^"\\]|\\.)*"$/)) {
    m = substr(d, RSTART + 1, RLENGTH - 2); DESC_REST = strip(substr(d, 1, RSTART - 1))
    gsub(/\\"/, "\"", m); return m
  }
  return ""
}
# a declared unit at the end of s ("1e-6 [m2]"): into UNIT, removed from s
function take_unit(s) {
  UNIT = ""
  if (match(s, /[ \t]\[[^]]*\]$/)) { UNIT = substr(s, RSTART + 2, RLENGTH - 3); s = strip(substr(s, 1, RSTART - 1)) }
  return s
}
function statement(s, doc,    kw, rest, n, parts, i, d, desc, name, val, typ) {
  s = strip(s)
  if (s == "") return
  kw = s; sub(/[ \t(].*/, "", kw)
  rest = strip(substr(s, length(kw) + 1))
  if (kw == "use") { if (!cls) uses[file] = uses[file] (uses[file] == "" ? "" : ", ") rest; return }
  if (!cls || intask) return
  if (kw == "param" || kw == "var" || kw == "alias") {
    n = split_top(rest, parts)
    for (i = 1; i <= n; i++) {
      desc = take_desc(parts[i]); d = DESC_REST
      if (desc == "" && doc != "") desc = doc
      if (kw == "param") {
        name = d; val = ""
        if (index(d, "=")) { name = strip(substr(d, 1, index(d, "=") - 1)); val = strip(substr(d, index(d, "=") + 1)) }
        name = take_unit(name); u = UNIT; val = take_unit(val); if (u == "") u = UNIT
        np[cls]++; pn[cls, np[cls]] = name; pv[cls, np[cls]] = val; pd[cls, np[cls]] = desc; pu[cls, np[cls]] = u
      } else if (kw == "alias") {
        name = strip(substr(d, 1, index(d, "=") - 1)); val = strip(substr(d, index(d, "=") + 1))
        na[cls]++; an[cls, na[cls]] = name; av[cls, na[cls]] = val; ad[cls, na[cls]] = desc
      } else {
        typ = ""; val = ""; name = d; rest2 = ""
        if (match(name, /^[A-Za-z_][A-Za-z0-9_]*(\[[^]]*\])?/)) { rest2 = strip(substr(name, RLENGTH + 1)); name = substr(name, 1, RLENGTH) }
        u = ""
        if (match(rest2, /^\[[^]]*\]/)) { u = substr(rest2, 2, RLENGTH - 2); rest2 = strip(substr(rest2, RLENGTH + 1)) }
        if (substr(rest2, 1, 1) == ":") typ = strip(substr(rest2, 2))   # a component: Type(modifications)
        else if (substr(rest2, 1, 1) == "=") { val = take_unit(strip(substr(rest2, 2))); if (u == "") u = UNIT }
        if (typ != "") { nc[cls]++; cn[cls, nc[cls]] = name; ct[cls, nc[cls]] = typ; cd[cls, nc[cls]] = desc }
        else { nv[cls]++; vn[cls, nv[cls]] = name; vv[cls, nv[cls]] = val; vd[cls, nv[cls]] = desc; vu[cls, nv[cls]] = u }
      }
    }
    return
  }
  if (kw == "fun") { nf[cls]++; fx[cls, nf[cls]] = rest; return }
  if (kw == "rel") { nr[cls]++; rx[cls, nr[cls]] = indent "rel " rest; return }
}
function open_block(s, doc,    kw, name, sup) {
  s = strip(s); kw = s; sub(/[ \t].*/, "", kw)
  if (kw == "class" && !cls) {
    name = s; sub(/^class[ \t]+/, "", name); sup = ""
    if (match(name, /[ \t]+super[ \t]+/)) { sup = strip(substr(name, RSTART + RLENGTH)); name = substr(name, 1, RSTART - 1) }
    cls = strip(name); depth = 1
    nclass++; order[nclass] = cls; cfile[cls] = file; csup[cls] = sup; cdoc[cls] = doc
    return
  }
  if (kw == "task" && !cls) {
    name = s; sub(/^task[ \t]+/, "", name); on = name
    sub(/[ \t].*/, "", name); sub(/^[^ \t]+[ \t]+on[ \t]+/, "", on)
    nt[file]++; tn[file, nt[file]] = name; ton[file, nt[file]] = strip(on); tdoc[file, nt[file]] = doc
    cls = "(task)"; intask = 1; depth = 1; return
  }
  if (cls) {   # a for block (or any other) inside a class
    depth++
    if (!intask) { nr[cls]++; rx[cls, nr[cls]] = indent s " {"; indent = indent "  " }
  }
}
function close_block() {
  if (!cls) return
  depth--
  if (depth == 0) { cls = ""; intask = 0; indent = ""; return }
  if (!intask) { indent = substr(indent, 3); nr[cls]++; rx[cls, nr[cls]] = indent "}" }
}
FNR == 1 { file = FILENAME; nfiles++; forder[nfiles] = file; head = 1; cls = ""; depth = 0; cur = ""; pend = "" }
head && /^\/\// && !/^\/\/\// { line = $0; sub(/^\/\/ ?/, "", line); fhead[file] = fhead[file] line "\n"; next }
{ head = 0 }
/^[ \t]*\/\/\// && cur ~ /^[ \t\n]*$/ {
  line = $0; sub(/^[ \t]*\/\/\/[ \t]?/, "", line); pend = pend (pend == "" ? "" : "\n") line; next
}
{
  line = $0; q = 0; incom = incom + 0
  for (i = 1; i <= length(line); i++) {
    c = substr(line, i, 1)
    if (incom) { if (c == "*" && substr(line, i + 1, 1) == "/") { incom = 0; i++ } continue }
    if (q) { cur = cur c; if (c == "\\") { i++; cur = cur substr(line, i, 1) } else if (c == "\"") q = 0; continue }
    if (c == "\"") { q = 1; cur = cur c; continue }
    if (c == "/" && substr(line, i + 1, 1) == "/") break
    if (c == "/" && substr(line, i + 1, 1) == "*") { incom = 1; i++; continue }
    if (c == "{") {
      if (cur ~ /^[ \t\n]*rel[ \t\n]/) { mb = 1; cur = cur c; continue }   # a method body { f }
      open_block(cur, pend); cur = ""; pend = ""; continue
    }
    if (c == "}") {
      if (mb) { mb = 0; cur = cur c; continue }
      if (strip(cur) != "") { statement(cur, pend); pend = "" }
      close_block(); cur = ""; continue
    }
    if (c == ";") { statement(cur, pend); cur = ""; pend = ""; continue }
    cur = cur c
  }
  cur = cur "\n"
}

# ---- output
function esc(s) { gsub(/\|/, "\\|", s); return s }
function code(s) { return s == "" ? "" : "`" esc(s) "`" }
function unit(s) { return s == "" ? "–" : "`" esc(s) "`" }
function para(s) { gsub(/\n/, " ", s); return s }
# every port of class c, its own and inherited (supers first, in order), once each
function ports(c,    list, n, i, s, sp, k) {
  if (c in seenp) return ""
  seenp[c] = 1; list = ""
  n = split(csup[c], sp, /[ \t]*,[ \t]*/)
  for (k = 1; k <= n; k++) if (sp[k] in cfile) list = list ports(sp[k])
  for (i = 1; i <= na[c]; i++) if (!((c, an[c, i]) in hidden)) list = list code(an[c, i] " = " av[c, i]) (ad[c, i] != "" ? " — " esc(ad[c, i]) : "") "; "
  return list
}
function anc_params(c, name,    n, sp, k) {   # is a parameter named name declared by a super of c?
  n = split(csup[c], sp, /[ \t]*,[ \t]*/)
  for (k = 1; k <= n; k++) { if ((sp[k], name) in hasp) return sp[k]; if (anc_params(sp[k], name) != "") return anc_params(sp[k], name) }
  return ""
}
END {
  for (k = 1; k <= nclass; k++) { c = order[k]; for (i = 1; i <= np[c]; i++) hasp[c, pn[c, i]] = 1 }
  print "# The knowledge base (`classes/`)"
  print ""
  print "<!-- Generated by scripts/classes-doc.sh from classes/*.nut: edit the class files and rerun it. -->"
  print ""
  print "Classes of functional elements (FEs), liquids and signals, each written once"
  print "as equations: the planner gives every instance the multi-port form its task"
  print "needs (`nutc plan` names it).  Units are SI, pressures gauge [Pa], flows"
  print "[m³/s]; every parameter and variable declares its unit (`[Pa]`, which nutc"
  print "checks in every relation; none where a law serves several domains) and states"
  print "the source of its default value in its description, shown here as written."
  print "Ports: left ports odd, right ports"
  print "even, potential first (A), then flow (B); B1 enters at the left, B2 leaves at"
  print "the right.  Use a file with `use \"hydraulics.nut\";` (it is found in the"
  print "installation'"'"'s `classes/`); `tests/e2e/classes.sh` checks the elements"
  print "against closed forms and published figures."
  print "[forms.md](forms.md) lists the forms each class takes in the examples"
  print "(read from `nutc plan`); `tests/e2e/kbcover.sh` checks that every class here"
  print "is in an example and that every example runs in `make test`."
  print ""
  for (k = 1; k <= nfiles; k++) {
    f = forder[k]; b = f; sub(/.*\//, "", b)
    anchor = b; gsub(/\./, "", anchor); printf "- [%s](#%s):", b, anchor
    for (j = 1; j <= nclass; j++) if (cfile[order[j]] == f) printf " `%s`", order[j]
    print ""
  }
  for (k = 1; k <= nfiles; k++) {
    f = forder[k]; b = f; sub(/.*\//, "", b)
    print ""; print "## " b; print ""
    if (fhead[f] != "") { print "```text"; printf "%s", fhead[f]; print "```"; print "" }
    if (uses[f] != "") { print "Uses " uses[f] "."; print "" }
    for (j = 1; j <= nclass; j++) {
      c = order[j]; if (cfile[c] != f) continue
      print ""; print "### " c (csup[c] != "" ? " (super " csup[c] ")" : ""); print ""
      if (cdoc[c] != "") { print "```text"; print cdoc[c]; print "```"; print "" }
      delete seenp; pl = ports(c)
      if (pl != "") { sub(/; $/, "", pl); print "Ports: " pl "."; print "" }
      if (np[c]) {
        print "| parameter | default | unit | description; source |"; print "|---|---|---|---|"
        for (i = 1; i <= np[c]; i++) {
          a = anc_params(c, pn[c, i])
          printf "| `%s` | %s | %s | %s%s |\n", pn[c, i], code(pv[c, i]), unit(pu[c, i]), esc(pd[c, i]), a != "" ? " (new default for " a "'"'"'s)" : ""
        }
        print ""
      }
      if (nv[c]) {
        print "| variable | start | unit | meaning |"; print "|---|---|---|---|"
        for (i = 1; i <= nv[c]; i++) printf "| `%s` | %s | %s | %s |\n", vn[c, i], code(vv[c, i]), unit(vu[c, i]), esc(vd[c, i])
        print ""
      }
      if (nc[c]) {
        print "| component | class and modifications | meaning |"; print "|---|---|---|"
        for (i = 1; i <= nc[c]; i++) printf "| `%s` | %s | %s |\n", cn[c, i], code(ct[c, i]), esc(cd[c, i])
        print ""
      }
      if (nf[c] || nr[c]) {
        print "```text"
        for (i = 1; i <= nf[c]; i++) print "fun " fx[c, i]
        for (i = 1; i <= nr[c]; i++) print rx[c, i]
        print "```"
      }
    }
    if (nt[f]) {
      print ""; print "Tasks in " b ":"; print ""
      for (i = 1; i <= nt[f]; i++) printf "- `%s` on `%s`%s\n", tn[f, i], ton[f, i], tdoc[f, i] != "" ? ": " para(tdoc[f, i]) : ""
    }
  }
  print ""
  print "## Checks"
  print ""
  print "`tests/e2e/classes.sh` (part of `make test`) runs tasks on these classes"
  print "(`tests/e2e/classes/*.nut`) against closed forms computed independently with"
  print "awk: one laminar resistance in the Y, Z, G and H forms; the orifice and its"
  print "regularisation through Δp = 0; the servo slit overlapped (gap leakage) and"
  print "open (orifice law, flow force); the tee; E, ρ and ν of the four liquids at"
  print "pressures, temperatures and air contents, Walther at its fit points;"
  print "friction, seal friction, backlash; the line; the crank kinematics; the pilot"
  print "stage at and off null; the signals; and a cylinder with two chambers and a"
  print "mass ringing at ω_h = sqrt((A²·E/m)·(1/VA + 1/VB)).  `examples/aileron/elements.nut`"
  print "has more single-element tasks (`nutc run examples/aileron/elements.nut -t slit_z`)."
}' $FILES | awk 'NF || !blank { print } { blank = !NF }'   # one blank line between blocks
}
if [ "$OUT" = - ]; then generate; else generate >"$OUT.tmp.$$" && mv "$OUT.tmp.$$" "$OUT"; fi
