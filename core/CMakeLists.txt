# isolab_core: the physics and numerics. Pure C++20: no Qt header anywhere in this folder.
file(GLOB_RECURSE ISOLAB_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(isolab_core STATIC ${ISOLAB_CORE_SOURCES})
target_include_directories(isolab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isolab_core PUBLIC Eigen3::Eigen Boost::headers muparser::muparser
                      PRIVATE isolab_warnings NLopt::nlopt)
# Eigen states in odeint: GCC 12 -Wuninitialized noise otherwise.
target_compile_definitions(isolab_core PUBLIC EIGEN_INITIALIZE_MATRICES_BY_ZERO)
set_target_properties(isolab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(isolab_core PUBLIC Threads::Threads)
# Small dense kernels written as plain loops for the compiler to vectorize, at -O2 too (GCC's
# default cost model there leaves loops with a remainder scalar); see numerics/HwClones.hpp.
set_source_files_properties(analysis/SmallLu.cpp numerics/DenseKernels.cpp PROPERTIES COMPILE_OPTIONS
                            $<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>)
