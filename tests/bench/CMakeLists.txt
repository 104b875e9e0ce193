# isolab_bench: Google Benchmark target (not a ctest: no timed assertions in tests).
file(GLOB ISOLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(isolab_bench ${ISOLAB_BENCH_SOURCES})
target_link_libraries(isolab_bench PRIVATE isolab_core benchmark::benchmark benchmark::benchmark_main
                      isolab_warnings)
