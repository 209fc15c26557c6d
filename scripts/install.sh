#!/bin/sh
# install.sh — `make install` and `make uninstall`.
#   sh scripts/install.sh install   DESTDIR PREFIX BUILD VERSION RT_LIBS
#   sh scripts/install.sh uninstall DESTDIR PREFIX
# install copies nutc, libnutrt.a, the headers a generated simulator needs,
# nutrt.pc (pkg-config), the knowledge base (share/nutc/classes), the
# runtime's sources (share/nutc/runtime: an FMU carries them), the docs and
# the man page into DESTDIR/PREFIX, and writes every file it made into
# share/nutc/MANIFEST; uninstall removes exactly those files, then the
# directories of nutc's own (share/nutc, share/doc/nutc) and any other
# directory the install made, when they are empty.
set -e
what=$1 dest=$2 prefix=$3
case "$prefix" in /*) ;; *) echo "install: PREFIX must be an absolute path, not '$prefix'" >&2; exit 2 ;; esac
root=$dest$prefix
manifest=$root/share/nutc/MANIFEST

# what goes where: "FILE DIRECTORY MODE", DIRECTORY under PREFIX
files() {
  echo "$build/nutc bin 755"
  echo "$build/libnutrt.a lib 644"
  echo "$build/nutrt.pc lib/pkgconfig 644"
  for f in runtime/nutrt.h runtime/nutrt_fmu.h; do echo "$f include 644"; done
  for f in classes/*.nut; do echo "$f share/nutc/classes 644"; done
  for f in runtime/*.c runtime/*.h; do echo "$f share/nutc/runtime 644"; done
  echo "docs/nutc.1 share/man/man1 644"
  for f in README.md LICENSE docs/*.md; do echo "$f share/doc/nutc 644"; done
  for f in docs/fig/*.svg docs/plots/*.svg; do [ -f "$f" ] && echo "$f share/doc/nutc/$(basename "$(dirname "$f")") 644"; done
  return 0
}

# the directories install made, deepest first (removed by uninstall when empty)
made_dirs=""
make_dir() {
  [ -d "$1" ] && return 0
  make_dir "$(dirname "$1")"
  mkdir "$1"
  made_dirs="$1 $made_dirs"
}

if [ "$what" = install ]; then
  build=$4 version=$5 rt_libs=$6
  [ -x "$build/nutc" ] && [ -f "$build/libnutrt.a" ] || { echo "install: build first (make)" >&2; exit 2; }
  # pkg-config: libnutrt.a is static, so its libraries are on the Libs line
  cat >"$build/nutrt.pc" <<PC
prefix=$prefix
libdir=\${prefix}/lib
includedir=\${prefix}/include

Name: nutrt
Description: the nutc numerical runtime that generated simulators link
Version: $version
Cflags: -I\${includedir}
Libs: -L\${libdir} -lnutrt $rt_libs
PC
  make_dir "$root/share/nutc"
  : >"$manifest.tmp"
  files >"$manifest.list"
  while read -r f dir mode; do
    make_dir "$root/$dir"
    to=$root/$dir/${f##*/}
    install -m "$mode" "$f" "$to.tmp" && mv "$to.tmp" "$to"   # whole, never half-copied
    echo "$prefix/$dir/${f##*/}" >>"$manifest.tmp"
  done <"$manifest.list"
  rm -f "$manifest.list"
  for d in $made_dirs; do echo "dir ${d#"$dest"}"; done >>"$manifest.tmp"
  mv "$manifest.tmp" "$manifest"
  echo "installed nutc in $root ($(grep -vc '^dir ' "$manifest") files; make uninstall removes them)"
elif [ "$what" = uninstall ]; then
  [ -f "$manifest" ] || { echo "uninstall: no nutc installed in $root (no $manifest)" >&2; exit 1; }
  n=0
  while read -r f; do
    case "$f" in "dir "*) continue ;; esac
    rm -f "$dest$f"; n=$((n + 1))
  done <"$manifest"
  dirs=$(sed -n 's/^dir //p' "$manifest")
  rm -f "$manifest"
  for d in "$root/share/doc/nutc/fig" "$root/share/doc/nutc/plots" "$root/share/doc/nutc" \
           "$root/share/nutc/classes" "$root/share/nutc/runtime" "$root/share/nutc"; do
    [ -d "$d" ] && rmdir "$d" 2>/dev/null || true
  done
  for d in $dirs; do [ -d "$dest$d" ] && rmdir "$dest$d" 2>/dev/null || true; done
  echo "removed nutc from $root ($n files)"
else
  echo "usage: sh scripts/install.sh install|uninstall DESTDIR PREFIX [BUILD VERSION RT_LIBS]" >&2
  exit 2
fi
