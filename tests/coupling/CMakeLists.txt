coflume_module_tests(coupling_tests coflume_coupling coflume_sph)
# The FMU tests load the FMUs and fixtures built in coupling/CMakeLists.txt.
if(TARGET coupling_tests)
  add_dependencies(coupling_tests coflume_test_oscillator_fmu coflume_piston_controller_fmu
    coflume_fmu_fixture_incomplete flume)  # the CLI tests run the flume binary
  target_compile_definitions(coupling_tests PRIVATE COFLUME_BINARY_DIR="${PROJECT_BINARY_DIR}"
    COFLUME_FMU_LIBRARY_DIR="${PROJECT_BINARY_DIR}/coupling/fmu_libraries")
endif()
