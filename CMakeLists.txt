cmake_minimum_required(VERSION 3.25)
project(Isolab VERSION 0.1.0 DESCRIPTION "Design workbench for low-natural-frequency vibration isolators"
        HOMEPAGE_URL "https://example.invalid/isolab" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(ISOLAB_WERROR "Treat warnings as errors" OFF)
option(ISOLAB_BUILD_TESTS "Build the tests" ON)
option(ISOLAB_BUILD_BENCH "Build the benchmark target isolab_bench" ON)

# One warnings target that every Isolab target links.
add_library(isolab_warnings INTERFACE)
target_compile_options(isolab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${ISOLAB_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)
# NLopt (libnlopt-cxx-dev): the optimiser of `isolab optimize` (core/analysis/Optimize).
find_package(NLopt 2.7 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Concurrent Test)
# After Qt6: the Qt 6 build of QCustomPlot (never the Qt 5 libQCustomPlot, which aborts at start).
find_package(QCustomPlotQt6 REQUIRED)

set(ISOLAB_VERSION ${PROJECT_VERSION})

# --- Reliability (issue 10): ISOLAB_SANITIZE / ISOLAB_FUZZ options -------------------------
include(installer/cmake/Reliability.cmake)
include(installer/cmake/Precompiled.cmake)
if(ISOLAB_FUZZ) # a fuzz build has only core, the resources and the fuzz targets
  add_subdirectory(core)
  add_subdirectory(resources)
  add_subdirectory(tests/fuzz)
  return()
endif()
# --- end reliability -----------------------------------------------------------------------

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(resources)
add_subdirectory(app)

if(ISOLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISOLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
add_subdirectory(installer)
