#!/usr/bin/env bash
# Builds the .deb and .tar.gz from a finished build tree with cpack (into a temporary folder,
# never into the build tree's own package files) and checks what a user would get:
# the files, the Debian control fields, the desktop entry, MIME type, metainfo and icons, the
# man page and the user manual, that lintian finds no error, and that the packaged binary runs.
#
# usage: test_package.sh BUILD_DIR SOURCE_DIR VERSION [CPACK]
# Exit 0 ok, 1 a check failed, 77 skipped (a tool is missing; ctest's SKIP_RETURN_CODE).
set -uo pipefail

build="$(cd "${1:?build dir}" && pwd)"
src="$(cd "${2:?source dir}" && pwd)"
version="${3:?version}"
cpack="${4:-cpack}"
appstream_id="invalid.example.isolab"
sizes=(16 24 32 48 64 128 256)

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; }
skip() { echo "SKIP: $*"; exit 77; }

# --- tools -----------------------------------------------------------------------------------
missing=()
need() { command -v "$1" >/dev/null 2>&1 || missing+=("$1 (package $2)"); }
need dpkg-deb dpkg
need dpkg-shlibdeps dpkg-dev
need desktop-file-validate desktop-file-utils
need appstreamcli appstream
need update-mime-database shared-mime-info
need man man-db
need lintian lintian
command -v "$cpack" >/dev/null 2>&1 || missing+=("$cpack (package cmake)")
if [ ${#missing[@]} -gt 0 ]; then
  skip "missing ${missing[*]}; installer/setup.sh installs them"
fi
[ -x "$build/app/isolab" ] || { echo "FAIL: $build/app/isolab is not built"; exit 1; }

tmp="$(mktemp -d "${TMPDIR:-/tmp}/isolab-package-test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# --- build the packages ----------------------------------------------------------------------
start=$(date +%s)
if ! (cd "$build" && "$cpack" --config "$build/CPackConfig.cmake" -B "$tmp/out") >"$tmp/cpack.log" 2>&1; then
  cat "$tmp/cpack.log"
  echo "FAIL: cpack"
  exit 1
fi
echo "cpack: $(($(date +%s) - start)) s"
arch="$(dpkg --print-architecture)"
deb="$tmp/out/isolab_${version}_${arch}.deb"
tgz="$tmp/out/isolab-${version}-Linux.tar.gz"
for f in "$deb" "$tgz"; do
  if [ -f "$f" ]; then ok "made $(basename "$f")"; else
    cat "$tmp/cpack.log"; echo "FAIL: no $(basename "$f") in: $(ls "$tmp/out")"; exit 1
  fi
done

# --- contents --------------------------------------------------------------------------------
expected=(
  bin/isolab
  share/applications/isolab.desktop
  share/icons/hicolor/scalable/apps/isolab.svg
  share/mime/packages/isolab.xml
  "share/metainfo/$appstream_id.metainfo.xml"
  share/doc/isolab/copyright
)
for s in "${sizes[@]}"; do expected+=("share/icons/hicolor/${s}x${s}/apps/isolab.png"); done
expected+=(share/man/man1/isolab.1.gz share/doc/isolab/changelog.gz)
# The whole manual: every page and picture of resources/manual (the element pages are
# generated at build time; the committed copies are checked equal by manual_pages_current).
manual=()
while IFS= read -r f; do manual+=("$f"); done < <(cd "$src/resources/manual" &&
  find . -path ./generator -prune -o -type f \( -name '*.md' -o -name '*.png' -o -name '*.svg' \) -print |
  sed 's|^\./||' | sort)
[ ${#manual[@]} -gt 20 ] || fail "only ${#manual[@]} manual files in $src/resources/manual"
for f in "${manual[@]}"; do expected+=("share/doc/isolab/manual/$f"); done
examples=()
for e in "$src"/resources/examples/*.isolab; do
  examples+=("$(basename "$e")")
  expected+=("share/isolab/examples/$(basename "$e")")
done
[ ${#examples[@]} -gt 0 ] || fail "no examples in $src/resources/examples"

dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./||' >"$tmp/deb.list"
tar -tzf "$tgz" | sed "s|^isolab-${version}-Linux/||" >"$tmp/tgz.list"
for p in "${expected[@]}"; do
  grep -qx "usr/$p" "$tmp/deb.list" || fail ".deb lacks /usr/$p"
  grep -qx "$p" "$tmp/tgz.list" || fail ".tar.gz lacks $p"
done
# Nothing outside /usr in the .deb (no /usr/local, no build paths).
if grep -v -e '^usr/' -e '^$' "$tmp/deb.list" | grep -q .; then
  fail ".deb has files outside /usr: $(grep -v -e '^usr/' -e '^$' "$tmp/deb.list" | tr '\n' ' ')"
fi
ok "contents (${#expected[@]} files in each package)"

mkdir -p "$tmp/root" "$tmp/tar"
dpkg-deb -x "$deb" "$tmp/root" || fail "dpkg-deb -x"
tar -xzf "$tgz" -C "$tmp/tar" || fail "tar -x"
root="$tmp/root/usr"
for e in "${examples[@]}"; do
  cmp -s "$src/resources/examples/$e" "$root/share/isolab/examples/$e" || fail "example $e differs from the source"
done

for f in "${manual[@]}"; do
  cmp -s "$src/resources/manual/$f" "$root/share/doc/isolab/manual/$f" || fail "manual file $f differs from the source"
done

# --- man page --------------------------------------------------------------------------------
manpage="$root/share/man/man1/isolab.1.gz"
if [ "$(head -c 2 "$manpage" | od -An -tx1 | tr -d ' \n')" != "1f8b" ]; then
  fail "isolab.1.gz is not gzip-compressed"
fi
if manout="$(MANWIDTH=100 man -l "$manpage" 2>"$tmp/man.err")" && [ ! -s "$tmp/man.err" ]; then
  ok "man -l renders isolab.1.gz"
else
  fail "man -l isolab.1.gz: $(cat "$tmp/man.err")"
fi
for section in NAME SYNOPSIS DESCRIPTION COMMANDS OPTIONS "EXIT STATUS" FILES EXAMPLES; do
  echo "$manout" | grep -q "^$section" || fail "man page lacks the section $section"
done
# Every sub-command that isolab --help lists has its entry.
commands="$(QT_QPA_PLATFORM=offscreen "$root/bin/isolab" --help 2>/dev/null | sed -n 's/^  isolab \([a-z][a-z-]*\).*/\1/p' | sort -u)"
[ -n "$commands" ] || fail "no sub-command found in isolab --help"
for c in $commands; do
  echo "$manout" | grep -Eq "^ {7}$c( |\$)" || fail "man page has no entry for isolab $c"
done
ok "man page lists $(echo "$commands" | wc -w) sub-commands"

# --- lintian ---------------------------------------------------------------------------------
# No errors. Warnings (none today) are printed so that a new one is seen.
start=$(date +%s)
lintian --tag-display-limit 0 "$deb" >"$tmp/lintian.txt" 2>&1
lintian_rc=$?
echo "lintian: $(($(date +%s) - start)) s"
if grep -q '^E:' "$tmp/lintian.txt"; then
  fail "lintian errors: $(grep '^E:' "$tmp/lintian.txt" | tr '\n' ' ')"
elif [ "$lintian_rc" -ne 0 ]; then
  fail "lintian exited $lintian_rc: $(cat "$tmp/lintian.txt")"
else
  ok "lintian: no errors ($(grep -c '^W:' "$tmp/lintian.txt") warnings)"
fi
grep '^W:' "$tmp/lintian.txt" | sed 's/^/  lintian /'

# --- control fields --------------------------------------------------------------------------
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = "isolab" ] || fail "Package is '$(field Package)'"
[ "$(field Version)" = "$version" ] || fail "Version is '$(field Version)', want $version"
[ "$(field Section)" = "science" ] || fail "Section is '$(field Section)'"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ -n "$(field Homepage)" ] || fail "no Homepage"
[ -n "$(field Description)" ] || fail "no Description"
depends="$(field Depends)"
echo "Depends: $depends"
# Package names alone, one a line ("libfoo (>= 1), bar | baz" -> libfoo, bar, baz).
echo "$depends" | tr ',|' '\n\n' | sed -e 's/(.*)//' -e 's/[[:space:]]//g' -e '/^$/d' >"$tmp/depends"
has_dep() { grep -qx "$1" "$tmp/depends"; }
has_dep libqt6core6 || fail "Depends lacks libqt6core6 (is CPACK_DEBIAN_PACKAGE_SHLIBDEPS on?)"
has_dep libqt6widgets6 || fail "Depends lacks libqt6widgets6"
has_dep qt6-qpa-plugins || fail "Depends lacks qt6-qpa-plugins (the GUI cannot start without a platform plugin)"
# QCustomPlot: the Qt 6 build only; the Qt 5 one (libqcustomplot2.1) aborts the program at start.
has_dep libqcustomplot2.1 && fail "Depends has the Qt 5 libqcustomplot2.1"
needed="$(LC_ALL=C readelf -d "$root/bin/isolab" 2>/dev/null | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
if echo "$needed" | grep -q '^libQCustomPlot\.so'; then
  fail "the packaged isolab links the Qt 5 libQCustomPlot.so"
fi
if echo "$needed" | grep -q '^libQCustomPlotQt6\.so'; then
  has_dep libqcustomplot2.1-qt6 || fail "isolab links libQCustomPlotQt6 but Depends lacks libqcustomplot2.1-qt6"
  has_dep libqcustomplot2.1-qt6 && ok "Depends has libqcustomplot2.1-qt6, not libqcustomplot2.1"
else
  echo "note: isolab does not link libQCustomPlotQt6 yet (no plot is used by the binary), so" \
       "Depends cannot name libqcustomplot2.1-qt6 yet; checked only that no Qt 5 QCustomPlot is there"
fi

# --- desktop entry ---------------------------------------------------------------------------
desktop="$root/share/applications/isolab.desktop"
if out="$(desktop-file-validate "$desktop" 2>&1)" && [ -z "$out" ]; then ok "desktop-file-validate"; else
  fail "desktop-file-validate: $out"
fi
key() { sed -n "s/^$1=//p" "$desktop" | head -1; }
[ "$(key Exec)" = "isolab %f" ] || fail "desktop Exec is '$(key Exec)'"
[ "$(key Icon)" = "isolab" ] || fail "desktop Icon is '$(key Icon)'"
case ";$(key MimeType)" in *";application/x-isolab;"*) ;; *) fail "desktop MimeType is '$(key MimeType)'" ;; esac
for c in Science Engineering; do
  case ";$(key Categories)" in *";$c;"*) ;; *) fail "desktop Categories '$(key Categories)' lacks $c" ;; esac
done
[ -x "$root/bin/$(key Exec | cut -d' ' -f1)" ] || fail "desktop Exec names no packaged binary"

# --- AppStream metainfo ----------------------------------------------------------------------
metainfo="$root/share/metainfo/$appstream_id.metainfo.xml"
if out="$(appstreamcli validate --no-net "$metainfo" 2>&1)"; then ok "appstreamcli validate"; else
  fail "appstreamcli validate: $out"
fi
grep -q "<id>$appstream_id</id>" "$metainfo" || fail "metainfo id is not $appstream_id"
grep -q '<launchable type="desktop-id">isolab.desktop</launchable>' "$metainfo" ||
  fail "metainfo does not launch isolab.desktop"
grep -q "<release version=\"$version\"" "$metainfo" ||
  fail "metainfo has no <release version=\"$version\"> (add one when the version changes)"

# --- MIME type -------------------------------------------------------------------------------
mkdir -p "$tmp/mime/packages"
cp "$root/share/mime/packages/isolab.xml" "$tmp/mime/packages/"
if out="$(XDG_DATA_DIRS="$tmp" update-mime-database "$tmp/mime" 2>&1)" && [ -z "$out" ]; then :; else
  fail "update-mime-database: $out"
fi
grep -q 'application/x-isolab:\*\.isolab' "$tmp/mime/globs2" 2>/dev/null ||
  fail "MIME glob *.isolab -> application/x-isolab missing"
grep -aq 'application/x-isolab' "$tmp/mime/magic" 2>/dev/null || fail "MIME magic for application/x-isolab missing"
grep -aq '"format": "isolab"' "$tmp/mime/magic" 2>/dev/null || fail "MIME magic does not match \"format\": \"isolab\""
ok "MIME database built from isolab.xml"

# --- icons -----------------------------------------------------------------------------------
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }
for s in "${sizes[@]}"; do
  f="$root/share/icons/hicolor/${s}x${s}/apps/isolab.png"
  [ -f "$f" ] || continue
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { fail "$f is not a PNG"; continue; }
  [ "$(png_size "$f")" = "${s}x${s}" ] || fail "$f is $(png_size "$f"), want ${s}x${s}"
done
grep -q '<svg' "$root/share/icons/hicolor/scalable/apps/isolab.svg" || fail "scalable icon is not SVG"
ok "icons"

# --- the packaged program runs ---------------------------------------------------------------
export QT_QPA_PLATFORM=offscreen
for exe in "$root/bin/isolab" "$tmp/tar/isolab-${version}-Linux/bin/isolab"; do
  out="$("$exe" --version 2>&1)"
  [ "$out" = "isolab $version" ] || fail "$exe --version said '$out', want 'isolab $version'"
done
ok "packaged isolab --version"
help="$("$root/bin/isolab" --help 2>&1)" || fail "isolab --help exited non-zero"
# The analyze entry is its usage line and the summary line under it.
analyze_entry="$(echo "$help" | grep -A1 '^ *isolab analyze ')"
if [ -z "$analyze_entry" ]; then
  fail "isolab --help does not list analyze"
elif echo "$analyze_entry" | grep -q 'not built yet'; then
  echo "note: isolab analyze is not built yet; skipped running it from the package"
else
  if out="$("$root/bin/isolab" analyze example:driver-seat 2>&1)" && [ -n "$out" ]; then
    ok "packaged isolab analyze example:driver-seat"
  else
    fail "packaged isolab analyze example:driver-seat: $out"
  fi
fi

echo "$(( ${#expected[@]} )) files checked; $failures failed"
[ "$failures" -eq 0 ]
