# libFuzzer target of the .isolab loader + validator (issue 10). Built only with -DISOLAB_FUZZ=ON
# (clang): installer/dev.sh fuzz [SECONDS] configures build-fuzz/, builds and runs it.
# The loader sources are compiled in directly (the app library drags in widgets and the GUI).
# Every source the reader and writer use (a new one added to them must be listed here too:
# `installer/dev.sh fuzz` fails to link otherwise).
set(_loader ProjectFile Migrations ProjectReader ProjectReaderElements ProjectWriter MultiAxisFile
    JsonErrorPath JsonWriter Examples PointsCsv)
list(TRANSFORM _loader PREPEND ${PROJECT_SOURCE_DIR}/app/)
list(TRANSFORM _loader APPEND .cpp)
add_executable(isolab_fuzz_projectfile fuzz_projectfile.cpp ${_loader})
target_include_directories(isolab_fuzz_projectfile PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(isolab_fuzz_projectfile PRIVATE isolab_core isolab_resources Qt6::Core
                      isolab_warnings)
target_link_options(isolab_fuzz_projectfile PRIVATE -fsanitize=fuzzer)
