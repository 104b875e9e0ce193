# Reliability builds (issue 10). Included by the top-level CMakeLists.txt before any target.
#
#   -DISOLAB_SANITIZE=ON  every target is built and linked with AddressSanitizer and
#                         UndefinedBehaviorSanitizer (GCC or clang). UB is fatal
#                         (-fno-sanitize-recover) so a test that triggers it fails.
#                         installer/dev.sh sanitize builds build-asan/ this way and runs ctest.
#   -DISOLAB_FUZZ=ON      clang only: core is instrumented for libFuzzer (+ ASan/UBSan) and only
#                         core, resources and tests/fuzz are built (no widgets, no GUI, no tests).
#                         installer/dev.sh fuzz builds build-fuzz/ this way and runs the fuzzer.
option(ISOLAB_SANITIZE "Build every target with -fsanitize=address,undefined" OFF)
option(ISOLAB_FUZZ "Build only the libFuzzer targets (clang; core + project-file loader)" OFF)

if(ISOLAB_SANITIZE AND ISOLAB_FUZZ)
  message(FATAL_ERROR "ISOLAB_SANITIZE and ISOLAB_FUZZ are separate builds (ISOLAB_FUZZ already "
                      "enables ASan and UBSan)")
endif()

if(ISOLAB_SANITIZE)
  set(_isolab_san -fsanitize=address,undefined -fno-omit-frame-pointer
                  -fno-sanitize-recover=undefined)
  add_compile_options(${_isolab_san})
  add_link_options(${_isolab_san})
  message(STATUS "Isolab: ASan + UBSan on every target")
endif()

if(ISOLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ISOLAB_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; -fsanitize=fuzzer (the libFuzzer main) only on the
  # fuzz executables (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "Isolab: fuzz build (libFuzzer + ASan + UBSan), core and tests/fuzz only")
endif()
