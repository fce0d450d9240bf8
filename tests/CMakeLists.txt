# One test executable per module; every *_test.cpp beside the module's folder joins it.
function(coflume_module_tests name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(NOT sources)
    return()   # a module without tests yet
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    COFLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    COFLUME_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  # OMP_WAIT_POLICY=PASSIVE: a thread waiting at a barrier sleeps instead of spinning. scripts/test.sh
  # runs ctest -j nproc and many tests use 2 threads, so threads outnumber cores; spinning threads then
  # take the core from the one they wait for (DamBreak.TwoRunsAreBitIdentical beside two busy threads:
  # 116 s spinning, 0.76 s passive). Results do not depend on it (docs/performance_sph.md). It
  # replaces a policy set by the user for the tests.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endfunction()

add_subdirectory(sph)
add_subdirectory(wavemaker)
add_subdirectory(coupling)

# The LNEC analysis' wave separation on synthetic tank series with known answers (Debian's python3, numpy and
# matplotlib come from scripts/setup.sh).
add_test(NAME LnecAnalyse.WaveSeparationSelfTest
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/lnec_analyse_selftest.py)
set_tests_properties(LnecAnalyse.WaveSeparationSelfTest PROPERTIES TIMEOUT 120)

# The accuracy-cost study's plan: every point of every physics base writes a scene the flume accepts, and
# each option changes only the section it names.
add_test(NAME AccuracyCost.PlannedScenesPassCheckAndOptionsChangeOneSection
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/accuracy_cost_selftest.py $<TARGET_FILE:flume>)
set_tests_properties(AccuracyCost.PlannedScenesPassCheckAndOptionsChangeOneSection PROPERTIES TIMEOUT 300)

# The two-signal inlet study's own checks: its modal flume's flux obeys continuity, a held piston keeps
# the packet's energy, and a gain G on the absorber gives |R| = |1 - G| (docs/studies/2026-12-24-two-signal-inlet.md).
add_test(NAME TwoSignalInletStudy.ContinuityEnergyAndLinearity
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/two_signal_inlet_study.py --self-check)
set_tests_properties(TwoSignalInletStudy.ContinuityEnergyAndLinearity PROPERTIES TIMEOUT 120)

# The hybrid inlet study's analysis (cases/hybrid_inlet) on synthetic records of its whole and hybrid scenes:
# a wave of known amplitude profile, wavenumber and second harmonic comes back to 1e-3.
add_test(NAME HybridInletStudy.AnalysisRecoversASyntheticWave
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/hybrid_inlet_study.py --self-check
                 --flume $<TARGET_FILE:flume>)
set_tests_properties(HybridInletStudy.AnalysisRecoversASyntheticWave PROPERTIES TIMEOUT 120)

# The density-drift reader's kernels (normalised, F their derivative) and its band ratio on a synthetic
# snapshot whose densities are the kernel sum / 1.02 (docs/physics.md, Adami walls, "Level under waves").
add_test(NAME DensityDrift.KernelsAndBandRatioSelfTest
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/density_drift.py --self-check)
set_tests_properties(DensityDrift.KernelsAndBandRatioSelfTest PROPERTIES TIMEOUT 120)

# libFuzzer targets for the scene and model-description parsers (clang only; docs/robustness.md).
option(COFLUME_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(COFLUME_FUZZ)
  add_subdirectory(fuzz)
endif()

# The installed product, used from outside the source and build trees (cmake --install).
add_test(NAME Install.InstalledFlumeRunsTheDefaultSceneAndFindsItsScripts
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(Install.InstalledFlumeRunsTheDefaultSceneAndFindsItsScripts PROPERTIES TIMEOUT 300)

# ParaView opens a run's snapshots with every XDMF reader, and scripts/paraview_view.py draws it
# (headless under Xvfb). Skipped where ParaView is not installed (scripts/setup.sh --paraview; CI
# installs it and runs tests/paraview_test.sh itself, where a skip fails: scripts/test_paraview.sh).
add_test(NAME ParaView.EveryXdmfReaderShowsOneCellPerParticleAndTheViewScriptDrawsTheFluid
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/paraview_test.sh $<TARGET_FILE:flume> ${PROJECT_SOURCE_DIR})
set_tests_properties(ParaView.EveryXdmfReaderShowsOneCellPerParticleAndTheViewScriptDrawsTheFluid
                     PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The accuracy study's job array (scripts/accuracy_cost.py plan) submitted to a single-node Slurm
# cluster the test brings up in its own folder, waited for and collected. Skipped where Slurm is not
# installed (scripts/setup.sh --slurm; CI installs it and runs the test itself: scripts/test_slurm.sh).
add_test(NAME Slurm.AccuracyStudyRunsAsAJobArrayOnASingleNodeCluster
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm_array_test.sh $<TARGET_FILE:flume>)
set_tests_properties(Slurm.AccuracyStudyRunsAsAJobArrayOnASingleNodeCluster
                     PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# The x86-64 flume and fluid library on an emulated CPU without AVX (qemu-user, Nehalem): the v3
# flume must fault there, `flume` must choose the x86-64 one, the fluid's tests pass, and a run is
# bit-identical to the same run here. Skipped without qemu-x86_64 (scripts/setup.sh installs it).
if(COFLUME_PORTABLE)
  add_test(NAME PortableCpu.FlumeChoosesAndRunsTheX86_64BuildOnAnEmulatedCpuWithoutAvx
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/portable_cpu_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(PortableCpu.FlumeChoosesAndRunsTheX86_64BuildOnAnEmulatedCpuWithoutAvx
                       PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77)
endif()
