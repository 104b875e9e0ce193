#!/usr/bin/env bash
# The README's two commands:
#   installer/dev.sh run  [FILE]  install what is missing, build, start the GUI (default example)
#   installer/dev.sh test         install what is missing, build, run the whole test suite
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${ISOLAB_BUILD_DIR:-$root/build}"
cmd="${1:-}"
[ $# -gt 0 ] && shift

build_all() {
  bash "$here/setup.sh"
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISOLAB_WERROR=$werror
  cmake --build "$build" --parallel "$(nproc)"
}

case "$cmd" in
  run)
    build_all
    exec "$build/app/isolab" "$@"
    ;;
  test)
    build_all
    cd "$build"
    QT_QPA_PLATFORM=offscreen ctest --output-on-failure --parallel "$(nproc)" "$@"
    ;;
  *)
    echo "usage: installer/dev.sh run [FILE] | test" >&2
    exit 2
    ;;
esac
