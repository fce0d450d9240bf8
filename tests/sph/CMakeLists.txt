coflume_module_tests(sph_tests coflume_sph)
# The lane tests (rate_passes_test.cpp) pass the four- and eight-double vector types of
# sph/core/lanes.hpp by value; where such a helper is not inlined (the -O0 sanitized build), g++ notes
# that the argument's ABI differs with AVX on. The helpers never cross a library boundary, so the
# note does not apply (the same as for coflume_sph, sph/CMakeLists.txt).
target_compile_options(sph_tests PRIVATE -Wno-psabi)
