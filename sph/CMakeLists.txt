# coflume_sph: the 2D weakly compressible SPH fluid. Knows nothing of wavemakers or coupling.
file(GLOB_RECURSE COFLUME_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coflume_sph STATIC ${COFLUME_SPH_SOURCES})
target_include_directories(coflume_sph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coflume_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(coflume_sph PRIVATE $<$<CONFIG:Release>:-march=x86-64-v3>)
# The pair loops' AVX-512 column functions (sph/core/rate_passes.hpp) instantiate the evaluator
# templates with eight-double lanes; g++ then notes that such a return type has another ABI where
# AVX-512 is off. Those functions are inlined into the AVX-512 ones and never cross a library
# boundary, so the note does not apply; the source pragmas cannot silence it, since g++ emits it at
# code generation, outside their scope.
target_compile_options(coflume_sph PRIVATE -Wno-psabi)
target_compile_options(coflume_sph PRIVATE ${COFLUME_SOLVER_COMPILE_OPTIONS})
