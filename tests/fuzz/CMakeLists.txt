# libFuzzer target of the .isolab loader + validator (issue 10). Built only with -DISOLAB_FUZZ=ON
# (clang): installer/dev.sh fuzz [SECONDS] configures build-fuzz/, builds and runs it.
# The loader sources are compiled in directly (the app library drags in widgets and the GUI).
add_executable(isolab_fuzz_projectfile fuzz_projectfile.cpp
               ${PROJECT_SOURCE_DIR}/app/ProjectFile.cpp ${PROJECT_SOURCE_DIR}/app/Migrations.cpp)
target_include_directories(isolab_fuzz_projectfile PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(isolab_fuzz_projectfile PRIVATE isolab_core isolab_resources Qt6::Core
                      isolab_warnings)
target_link_options(isolab_fuzz_projectfile PRIVATE -fsanitize=fuzzer)
