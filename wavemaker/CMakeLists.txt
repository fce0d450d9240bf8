# coflume_wavemaker: linear wave theory, generation, absorption, drift correction (SUNDIALS), and the
# modal linear flume surrogate. Knows nothing of SPH or coupling.
file(GLOB_RECURSE COFLUME_WAVEMAKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(coflume_wavemaker STATIC ${COFLUME_WAVEMAKER_SOURCES})
target_include_directories(coflume_wavemaker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coflume_wavemaker PUBLIC Eigen3::Eigen SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial)
target_compile_options(coflume_wavemaker PRIVATE ${COFLUME_SOLVER_COMPILE_OPTIONS})
