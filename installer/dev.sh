#!/usr/bin/env bash
# The README's two commands:
#   installer/dev.sh run  [FILE]  install what is missing, build, start the GUI (default example)
#   installer/dev.sh test         install what is missing, build, run the whole test suite
# Reliability (issue 10):
#   installer/dev.sh sanitize     build build-asan/ with ASan + UBSan (-DISOLAB_SANITIZE=ON) and
#                                 run the whole suite under it
#   installer/dev.sh fuzz [SECS]  build build-fuzz/ with clang + libFuzzer and fuzz the project
#                                 file loader for SECS seconds (default 60); crashes are written
#                                 to build-fuzz/artifacts/ and make the command fail
# GUI monkey (issue 13):
#   installer/dev.sh monkey [SECS] build the monkey test and run it for SECS seconds (default
#                                 600) of seeded random events on the offscreen main window;
#                                 ISOLAB_MONKEY_SEED picks the seed (default: from the clock,
#                                 printed). With ISOLAB_MONKEY_ASAN=1 it runs in build-asan/.
# Large studies (issue 22):
#   installer/dev.sh cluster-test [SHARDS…]  as root: start a single-node Slurm cluster on
#                                 loopback, run a 400-sample tolerance study of carrella-qzs
#                                 with installer/slurm/submit.sh for each SHARDS (default 1 2 8),
#                                 print the run times, check each summary against the
#                                 unsharded run; ISOLAB_CLUSTER_SAMPLES changes the 400
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${ISOLAB_BUILD_DIR:-$root/build}"
cmd="${1:-}"
# The sanitizer build (sanitize, monkey with ISOLAB_MONKEY_ASAN=1). -O1 -g1: line tables, so
# ASan's reports still name file and line; it is CI's second full build, and -O2 -g made it
# minutes slower.
asan_cmake=(-DISOLAB_SANITIZE=ON -DISOLAB_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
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
    # CI only (CI=true): the same suite again under ASan + UBSan in build-asan/ (a second full
    # build, ~1.5 min of tests). Developers run it with `installer/dev.sh sanitize`.
    if [ "${CI:-}" = "true" ] && [ "${ISOLAB_CI_SANITIZE:-1}" = "1" ]; then
      bash "$here/dev.sh" sanitize
    fi
    ;;
  sanitize)
    bash "$here/setup.sh"
    asan="${ISOLAB_ASAN_BUILD_DIR:-$root/build-asan}"
    cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISOLAB_WERROR=ON \
      "${asan_cmake[@]}"
    cmake --build "$asan" --parallel "$(nproc)"
    cd "$asan"
    # installer_package (cpack of this tree) says nothing about memory safety: not run here.
    ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0}" \
    LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/cmake/lsan.supp:print_suppressions=0}" \
    UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    QT_QPA_PLATFORM=offscreen ctest --output-on-failure --parallel "$(nproc)" -E '^installer_package$' "$@"
    ;;
  fuzz)
    secs="${1:-60}"
    bash "$here/setup.sh" fuzz
    fuzzb="${ISOLAB_FUZZ_BUILD_DIR:-$root/build-fuzz}"
    CC=clang CXX=clang++ cmake -S "$root" -B "$fuzzb" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DISOLAB_FUZZ=ON -DISOLAB_BUILD_TESTS=OFF -DISOLAB_BUILD_BENCH=OFF
    cmake --build "$fuzzb" --parallel "$(nproc)"
    mkdir -p "$fuzzb/corpus" "$fuzzb/artifacts"
    # Seeds: the bundled examples and every test file; new inputs go to $fuzzb/corpus.
    "$fuzzb/tests/fuzz/isolab_fuzz_projectfile" -max_total_time="$secs" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -dict="$root/tests/fuzz/isolab.dict" \
      -artifact_prefix="$fuzzb/artifacts/" -print_final_stats=1 \
      "$fuzzb/corpus" "$root/resources/examples" "$root/tests/data" "$root/tests/data/malformed"
    ;;
  monkey)
    secs="${1:-600}"
    bash "$here/setup.sh"
    mbuild="$build"
    extra=()
    if [ "${ISOLAB_MONKEY_ASAN:-0}" = "1" ]; then
      mbuild="${ISOLAB_ASAN_BUILD_DIR:-$root/build-asan}"
      extra=(-DISOLAB_WERROR=ON "${asan_cmake[@]}") # as `sanitize` configures it: no rebuild
    fi
    cmake -S "$root" -B "$mbuild" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}"
    cmake --build "$mbuild" --parallel "$(nproc)" --target app_test_monkey
    seed="${ISOLAB_MONKEY_SEED:-$(date +%s)}"
    echo "monkey: seed $seed, $secs s (a crash: add the seed to regressionSeeds_data in tests/app/test_monkey.cpp)"
    ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0}" \
    LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/cmake/lsan.supp:print_suppressions=0}" \
    UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    QT_QPA_PLATFORM=offscreen ISOLAB_MONKEY_SECONDS="$secs" ISOLAB_MONKEY_SEED="$seed" \
      "$mbuild/tests/app_test_monkey" monkey
    ;;
  cluster-test)
    bash "$here/setup.sh"
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    cmake --build "$build" --parallel "$(nproc)" --target isolab
    [ $# -gt 0 ] || set -- 1 2 8
    bash "$root/tests/installer/test_slurm.sh" "$build/app/isolab" "$root" \
      "${ISOLAB_CLUSTER_SAMPLES:-400}" "$@"
    ;;
  *)
    echo "usage: installer/dev.sh run [FILE] | test | sanitize | fuzz [SECONDS] | monkey [SECONDS] | cluster-test [SHARDS…]" >&2
    exit 2
    ;;
esac
