# One test executable per tests/<folder>/test_*.cpp; ctest discovers each.
function(isolab_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${folder}_${name})
    add_executable(${target} ${src})
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_link_libraries(${target} PRIVATE ${ARGN} Qt6::Test isolab_warnings)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
      ISOLAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      ISOLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
      ISOLAB_EXE="$<TARGET_FILE:isolab>")
    # Not for the seven widget tests: building their header (~18 s, 400 MB) saves no more.
    if("${ARGV1}" STREQUAL "isolab_core")
      isolab_test_pch(${target} core <QtTest> <Eigen/Dense> ${ISOLAB_PCH_STD})
    elseif("${ARGV1}" STREQUAL "isolab_app")
      isolab_test_pch(${target} app <QtTest> ${ISOLAB_PCH_QT})
    endif()
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
  endforeach()
endfunction()

isolab_add_tests(core isolab_core)
# The fast stepped sine is checked on the bundled examples, read through the app's project file.
target_link_libraries(core_test_dynamics_speed PRIVATE isolab_app)
# The app's definitions (QT_WIDGETS_LIB) would not match the core tests' precompiled header.
set_target_properties(core_test_dynamics_speed PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
isolab_add_tests(app isolab_app)
isolab_add_tests(widgets isolab_widgets)
isolab_add_tests(cli isolab_app)
isolab_add_tests(reliability isolab_app)

# Packaging: cpack from this build tree into a temporary folder, then checks the .deb and
# .tar.gz (files, Depends, desktop entry, MIME, metainfo, icons, the packaged binary runs).
# Needs only the isolab target built. Skipped (77) where dpkg-deb or a validator is missing.
add_test(NAME installer_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installer/test_package.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${CMAKE_CPACK_COMMAND})
set_tests_properties(installer_package PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Large studies on the schedulers engineers already have (issue 22): 4 tolerance shards through
# GNU parallel merge to the unsharded summary, a failed shard resumes; a real single-node Slurm
# cluster (munged, slurmctld -D, slurmd -D started by the test as root on loopback, stopped by
# their pids) runs installer/slurm/submit.sh. Both fail loudly when they cannot run.
add_test(NAME installer_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installer/test_parallel.sh $<TARGET_FILE:isolab>)
set_tests_properties(installer_parallel PROPERTIES TIMEOUT 300)
add_test(NAME installer_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installer/test_slurm.sh $<TARGET_FILE:isolab>
                 ${PROJECT_SOURCE_DIR} 40 4)
set_tests_properties(installer_slurm PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Real X events (issue 13): a QtTest binary run by run_x11.sh on its own Xvfb with openbox, the
# mouse and keyboard driven from outside with xdotool (installer/setup.sh installs all three).
add_executable(gui-x11_x11_events ${CMAKE_CURRENT_SOURCE_DIR}/gui-x11/x11_events.cpp)
set_target_properties(gui-x11_x11_events PROPERTIES AUTOMOC ON)
target_link_libraries(gui-x11_x11_events PRIVATE isolab_app Qt6::Test isolab_warnings)
target_include_directories(gui-x11_x11_events PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/app)
add_test(NAME gui-x11_x11_events
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui-x11/run_x11.sh
                 $<TARGET_FILE:gui-x11_x11_events>)
set_tests_properties(gui-x11_x11_events PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# The manual's element pages committed in resources/manual/elements/ are what the catalogue
# generates (regenerate with: cmake --build build --target manual_pages).
add_test(NAME manual_pages_current
         COMMAND isolab_manualgen --check ${PROJECT_SOURCE_DIR}/resources/manual/elements)
