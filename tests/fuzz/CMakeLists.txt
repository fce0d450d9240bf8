# libFuzzer targets: scene_fuzzer (coupling/scene), scene_build_fuzzer (the scene loaded, held to
# its particle estimate and built: flume check's work) and model_description_fuzzer
# (coupling/fmu/model_description). Built only with -DCOFLUME_FUZZ=ON and clang; see
# docs/robustness.md and scripts/fuzz.sh. Everything the parsers reach is compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link) and ASan + UBSan, so a memory or UB bug anywhere on
# the load path stops the fuzzer: coflume_sph and coflume_wavemaker (the scene schema takes their
# registries and validates the controller), and the parser sources of coupling/ compiled here into
# coflume_fuzz_parsers (the rest of coflume_coupling, outputs and runs, is not reached). Build only
# the fuzz targets in a fuzz build folder (the FMU shared objects are not instrumented).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COFLUME_FUZZ=ON needs clang (libFuzzer); configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

# The parsers are single-threaded: the fuzz build compiles the OpenMP pragmas away (-fopenmp-simd)
# so that a fuzz process stays on its one core; libomp stays linked for omp_get_max_threads().
set_property(TARGET OpenMP::OpenMP_CXX PROPERTY INTERFACE_COMPILE_OPTIONS -fopenmp-simd)

set(COFLUME_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
foreach(lib coflume_sph coflume_wavemaker)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${COFLUME_FUZZ_SANITIZERS}
                                        -fno-omit-frame-pointer)
  # Whatever links an instrumented library needs the sanitizer runtimes.
  target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
endforeach()

find_package(tinyxml2 REQUIRED)
pkg_check_modules(FUZZ_LIBZIP REQUIRED IMPORTED_TARGET libzip)
# The scene loader checks a controller_fmu by loading it (coupling/fmu: unpack, describe, dlopen).
file(GLOB COFLUME_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/coupling/scene/*.cpp
  ${PROJECT_SOURCE_DIR}/coupling/fmu/*.cpp)
add_library(coflume_fuzz_parsers STATIC ${COFLUME_SCENE_SOURCES} ${PROJECT_SOURCE_DIR}/coupling/cosim/component.cpp)
target_include_directories(coflume_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coflume_fuzz_parsers PUBLIC coflume_sph coflume_wavemaker yaml-cpp fmt::fmt
  tinyxml2::tinyxml2 PkgConfig::FUZZ_LIBZIP ${CMAKE_DL_LIBS})
target_compile_options(coflume_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link ${COFLUME_FUZZ_SANITIZERS}
                                                    -fno-omit-frame-pointer)

function(coflume_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE coflume_fuzz_parsers)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${COFLUME_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${COFLUME_FUZZ_SANITIZERS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

coflume_fuzzer(scene_fuzzer)
coflume_fuzzer(scene_build_fuzzer)
coflume_fuzzer(model_description_fuzzer)
add_custom_target(coflume_fuzzers DEPENDS scene_fuzzer scene_build_fuzzer model_description_fuzzer)
