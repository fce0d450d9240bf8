coflume_module_tests(sph_tests coflume_sph)
# The lane tests (rate_passes_test.cpp) pass the four- and eight-double vector types of
# sph/core/lanes.hpp by value; where such a helper is not inlined (the -O0 sanitized build), g++ notes
# that the argument's ABI differs with AVX on. The helpers never cross a library boundary, so the
# note does not apply (the same as for coflume_sph, sph/CMakeLists.txt).
target_compile_options(sph_tests PRIVATE -Wno-psabi)

# The same tests on the x86-64 library (CPUs without AVX2). Not registered with ctest directly: the
# emulated-CPU test runs them under qemu-user on a CPU model without AVX (tests/portable_cpu_test.sh).
if(COFLUME_PORTABLE AND TARGET sph_tests)
  get_target_property(sph_test_sources sph_tests SOURCES)
  add_executable(sph_tests_x86_64 ${sph_test_sources})
  target_link_libraries(sph_tests_x86_64 PRIVATE coflume_sph_x86_64 GTest::gtest GTest::gmock GTest::gtest_main)
  get_target_property(sph_test_definitions sph_tests COMPILE_DEFINITIONS)
  target_compile_definitions(sph_tests_x86_64 PRIVATE ${sph_test_definitions})
  target_compile_options(sph_tests_x86_64 PRIVATE -Wno-psabi)
endif()
