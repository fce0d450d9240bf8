# coflume_sph: the 2D weakly compressible SPH fluid. Knows nothing of wavemakers or coupling.
#
# The library is built once per instruction-set level (docs/architecture.md, "Instruction sets"):
#   coflume_sph         x86-64-v3 (AVX2, FMA): the AVX2 lanes, and the AVX-512 columns where the CPU
#                       has them (sph/core/rate_passes.hpp). Tests and benchmarks link it.
#   coflume_sph_x86_64  the x86-64 baseline (SSE2), for CPUs without AVX2 (COFLUME_PORTABLE, on by
#                       default). The same sources; the four-double lanes become SSE2 pairs and no
#                       multiply-add is fused, so its last bits differ from the v3 library's.
# The `flume` command (coupling/launcher) starts the flume built on the best level the CPU has.
# coflume_sph_headers carries what a user of the library compiles against (the coupling layer links
# it, and each program then names the one coflume_sph_* it links, so the two never meet in a link).
file(GLOB_RECURSE COFLUME_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coflume_sph_headers INTERFACE)
target_include_directories(coflume_sph_headers INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(coflume_sph_headers INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)

# coflume_sph_library(<target> <ISA level name> [compile options...])
function(coflume_sph_library target isa)
  add_library(${target} STATIC ${COFLUME_SPH_SOURCES})
  target_link_libraries(${target} PUBLIC coflume_sph_headers)
  target_compile_definitions(${target} PRIVATE COFLUME_SPH_ISA="${isa}")
  target_compile_options(${target} PRIVATE ${ARGN})
  # The pair loops' AVX-512 column functions (sph/core/rate_passes.hpp) instantiate the evaluator
  # templates with eight-double lanes; g++ then notes that such a return type has another ABI where
  # AVX-512 is off. Those functions are inlined into the AVX-512 ones and never cross a library
  # boundary, so the note does not apply; the source pragmas cannot silence it, since g++ emits it at
  # code generation, outside their scope.
  target_compile_options(${target} PRIVATE -Wno-psabi ${COFLUME_SOLVER_COMPILE_OPTIONS})
endfunction()

coflume_sph_library(coflume_sph x86-64-v3 -march=x86-64-v3)
if(COFLUME_PORTABLE)
  coflume_sph_library(coflume_sph_x86_64 x86-64)
endif()
