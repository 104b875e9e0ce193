# isolab_bench: Google Benchmark target (not a ctest: no timed assertions in tests).
file(GLOB ISOLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(isolab_bench ${ISOLAB_BENCH_SOURCES})
target_link_libraries(isolab_bench PRIVATE isolab_core benchmark::benchmark benchmark::benchmark_main
                      isolab_warnings)
target_include_directories(isolab_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..) # support/
# bench_dynamics.cpp times every bundled example, read through the app's project file.
target_link_libraries(isolab_bench PRIVATE isolab_app)
target_compile_definitions(isolab_bench PRIVATE
                           ISOLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")

# isolab_gui_bench: from a synthetic mouse move on a drag handle to every cheap view replotted,
# offscreen; prints median and 95th percentile (not a ctest).
add_executable(isolab_gui_bench gui_bench_drag.cpp)
set_target_properties(isolab_gui_bench PROPERTIES AUTOMOC ON)
target_link_libraries(isolab_gui_bench PRIVATE isolab_app Qt6::Test isolab_warnings)
