cmake_minimum_required(VERSION 3.25)
project(CoFlume VERSION 0.1.0 LANGUAGES C CXX)

# A 2D weakly compressible SPH flume (sph/), a piston-wavemaker controller (wavemaker/) and the
# co-simulation layer that couples them (coupling/). See docs/architecture.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # the controller FMU is a shared object
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COFLUME_TESTS "Build the unit and validation tests" ON)
option(COFLUME_BENCH "Build the benchmark programs" ON)
option(COFLUME_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(COFLUME_PORTABLE "Also build the flume for x86-64 CPUs without AVX2 (sph/CMakeLists.txt)" ON)

# Release flags: -O3 plus -fno-math-errno so that sqrt in the pair loops vectorises (a sqrt that may
# set errno blocks it with g++). No -ffast-math: results must stay bit-reproducible and IEEE.
string(APPEND CMAKE_CXX_FLAGS_RELEASE " -fno-math-errno")
add_compile_options(-Wall -Wextra -Wpedantic)
if(COFLUME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Compile options for the two solver libraries only (coflume_sph, coflume_wavemaker), placed after the
# build type's flags so that they win. The sanitized CI build (scripts/test_sanitized.sh) compiles
# everything at -O0, which shortens its build by about a fifth, and sets -O1 here: the tests spend
# their time stepping these two libraries. Empty by default.
set(COFLUME_SOLVER_COMPILE_OPTIONS "" CACHE STRING
    "Extra compile options for coflume_sph and coflume_wavemaker (a ;-list), after the build type's flags")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)

# SUNDIALS 6.4 (Debian 12) ships CMake config files.
find_package(SUNDIALS REQUIRED COMPONENTS cvode arkode nvecserial)

add_subdirectory(sph)
add_subdirectory(wavemaker)
add_subdirectory(coupling)

if(COFLUME_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(COFLUME_BENCH)
  add_subdirectory(bench)
endif()

# Installation (cmake --install BUILD --prefix PREFIX): the flume command, the controller FMU, the
# plot and study scripts (the installed flume finds plot_controller.py in share/coflume/scripts),
# the example cases and the docs.
include(GNUInstallDirs)
install(TARGETS flume RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${COFLUME_FLUME_VARIANTS} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/coflume)
install(FILES ${PROJECT_BINARY_DIR}/coflume_piston_controller.fmu DESTINATION ${CMAKE_INSTALL_DATADIR}/coflume/fmu)
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/coflume/scripts USE_SOURCE_PERMISSIONS
        FILES_MATCHING PATTERN "*.py" PATTERN "*.sh" PATTERN "*.yaml")
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/coflume/cases)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/coflume)   # Debian's name, lower case

# The Debian package (cpack -G DEB in the build folder: coflume_VERSION_ARCH.deb, installed under /usr).
# The shared libraries' package dependencies are computed by dpkg-shlibdeps from the installed
# binaries; the Python the plot and study scripts need is recommended, not required.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME coflume)
set(CPACK_PACKAGE_VENDOR "CoFlume")
set(CPACK_PACKAGE_CONTACT "CoFlume developers <coflume@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "numerical wave flume: 2D SPH fluid coupled to a piston-wavemaker controller")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3, python3-numpy, python3-matplotlib, python3-h5py, python3-yaml")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-scipy")  # scripts/fit_rational_absorption.py only
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "A 2D weakly compressible SPH fluid and a piston-wavemaker control model with active wave absorption, run as coupled co-simulation components.")
include(CPack)
