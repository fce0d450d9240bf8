# coflume_coupling: the only module that knows both the fluid and the controller: co-simulation
# components and master, scene loading, outputs, FMU import/export. The `flume` command sits on it.
find_package(tinyxml2 REQUIRED)  # XML: the snapshot XDMF tests read it back (and FMU model descriptions)
find_package(ZLIB REQUIRED)      # CRC-32 of checkpoints
file(GLOB_RECURSE COFLUME_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER COFLUME_COUPLING_SOURCES EXCLUDE REGEX "/(app|fmu_export|launcher)/")
add_library(coflume_coupling STATIC ${COFLUME_COUPLING_SOURCES})
target_include_directories(coflume_coupling PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(coflume_coupling PRIVATE COFLUME_VERSION="${PROJECT_VERSION}")
# The commit the build came from (flume --version, the manifest), refreshed at every build.
set(COFLUME_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated/coflume_commit.hpp)
add_custom_target(coflume_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${COFLUME_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/scripts/commit_header.cmake
  BYPRODUCTS ${COFLUME_COMMIT_HEADER}
  COMMENT "Recording the git commit")
add_dependencies(coflume_coupling coflume_commit)
target_include_directories(coflume_coupling PRIVATE ${PROJECT_BINARY_DIR}/generated)
# The fluid's headers only: each program links the coflume_sph_* of its instruction-set level after
# this library (sph/CMakeLists.txt).
target_link_libraries(coflume_coupling PUBLIC coflume_sph_headers coflume_wavemaker yaml-cpp fmt::fmt
  nlohmann_json::nlohmann_json tinyxml2::tinyxml2 ZLIB::ZLIB ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES} ${CMAKE_DL_LIBS})

# The flume program once per instruction-set level, flume-<level> (flume-x86-64-v3 on coflume_sph,
# flume-x86-64 on coflume_sph_x86_64), and the `flume` command that starts the best one this CPU
# runs (coupling/launcher/flume_launcher.cpp). Built beside each other in the build folder; installed
# as bin/flume and libexec/coflume/flume-<level>.
file(GLOB COFLUME_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_library(coflume_app OBJECT ${COFLUME_APP_SOURCES})   # compiled once, linked into each flume-<level>
target_link_libraries(coflume_app PUBLIC coflume_coupling CLI11::CLI11)
target_compile_definitions(coflume_app PRIVATE COFLUME_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
set(COFLUME_FLUME_VARIANTS "")
function(coflume_flume_variant isa sph_library)
  add_executable(flume-${isa} $<TARGET_OBJECTS:coflume_app>)
  target_link_libraries(flume-${isa} PRIVATE coflume_coupling ${sph_library} CLI11::CLI11)
  set_target_properties(flume-${isa} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  add_dependencies(flume flume-${isa})
  set(COFLUME_FLUME_VARIANTS ${COFLUME_FLUME_VARIANTS} flume-${isa} PARENT_SCOPE)
endfunction()
add_executable(flume ${CMAKE_CURRENT_SOURCE_DIR}/launcher/flume_launcher.cpp)
set_target_properties(flume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
coflume_flume_variant(x86-64-v3 coflume_sph)
if(COFLUME_PORTABLE)
  coflume_flume_variant(x86-64 coflume_sph_x86_64)
endif()
set(COFLUME_FLUME_VARIANTS ${COFLUME_FLUME_VARIANTS} PARENT_SCOPE)

# FMU import: libzip (unpack), tinyxml2 (modelDescription.xml), dl (load the binary).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
target_link_libraries(coflume_coupling PUBLIC PkgConfig::LIBZIP PkgConfig::TINYXML2)

# FMU export: coflume_add_fmu(<model identifier> SOURCES <model sources> [LIBRARIES <static libs>])
# builds <id>.so (only the fmi2* functions visible: -fvisibility=hidden plus a version script, so
# statically linked libraries such as SUNDIALS stay private), a generator that writes its
# modelDescription.xml from the same ComponentDescription, and zips both into ${PROJECT_BINARY_DIR}/<id>.fmu.
set(COFLUME_FMU_EXPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fmu_export)
#   SOURCES: compiled into both the FMU and the generator; FMU_SOURCES and LIBRARIES: the FMU only
#   (e.g. the wavemaker sources and SUNDIALS static); GENERATOR_LIBRARIES: the generator only.
function(coflume_add_fmu id)
  cmake_parse_arguments(FMU "" "" "SOURCES;FMU_SOURCES;LIBRARIES;GENERATOR_LIBRARIES" ${ARGN})
  set(core ${CMAKE_CURRENT_SOURCE_DIR}/cosim/component.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fmu/description_guid.cpp)
  add_library(${id} SHARED ${COFLUME_FMU_EXPORT_DIR}/fmi2_export.cpp ${core} ${FMU_SOURCES} ${FMU_FMU_SOURCES})
  target_include_directories(${id} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${id} PRIVATE fmt::fmt-header-only ${FMU_LIBRARIES})
  set_target_properties(${id} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON LINK_DEPENDS ${COFLUME_FMU_EXPORT_DIR}/fmi2_exports.map
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmu_libraries)
  target_link_options(${id} PRIVATE -Wl,--version-script=${COFLUME_FMU_EXPORT_DIR}/fmi2_exports.map -Wl,-z,defs)

  add_executable(${id}_model_description ${COFLUME_FMU_EXPORT_DIR}/model_description_main.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/fmu/model_description.cpp ${core} ${FMU_SOURCES})
  target_include_directories(${id}_model_description PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${id}_model_description PRIVATE fmt::fmt PkgConfig::TINYXML2 ${FMU_GENERATOR_LIBRARIES})

  set(stage ${CMAKE_CURRENT_BINARY_DIR}/fmu_stage/${id})
  set(fmu ${PROJECT_BINARY_DIR}/${id}.fmu)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage} ${fmu}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64
    COMMAND $<TARGET_FILE:${id}_model_description> ${stage}/modelDescription.xml ${PROJECT_VERSION}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${id}> ${stage}/binaries/linux64/${id}.so
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} zip -q -r -X ${fmu} modelDescription.xml binaries
    DEPENDS ${id} ${id}_model_description
    COMMENT "Packing FMU ${id}.fmu")
  add_custom_target(${id}_fmu ALL DEPENDS ${fmu})
endfunction()

# The test oscillator FMU (a small reference model for the import/export round trip).
coflume_add_fmu(coflume_test_oscillator SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cosim/oscillator_component.cpp
  ${COFLUME_FMU_EXPORT_DIR}/oscillator_fmu.cpp)

# The piston controller FMU (the issue's deliverable, build/coflume_piston_controller.fmu). The
# wavemaker sources are compiled into it and SUNDIALS is linked statically, so the .so needs nothing
# but libstdc++/libc, and the version script keeps every SUNDIALS and CoFlume symbol local.
file(GLOB_RECURSE COFLUME_WAVEMAKER_FMU_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/wavemaker/*.cpp)
coflume_add_fmu(coflume_piston_controller
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cosim/controller_component.cpp ${COFLUME_FMU_EXPORT_DIR}/piston_controller_fmu.cpp
  FMU_SOURCES ${COFLUME_WAVEMAKER_FMU_SOURCES}
  LIBRARIES Eigen3::Eigen SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
  GENERATOR_LIBRARIES coflume_wavemaker)

# A deliberately incomplete FMU binary for the importer's error test (exports only two functions).
if(COFLUME_TESTS)
  add_library(coflume_fmu_fixture_incomplete SHARED ${PROJECT_SOURCE_DIR}/tests/coupling/fmu_fixture_incomplete.cpp)
  set_target_properties(coflume_fmu_fixture_incomplete PROPERTIES PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fmu_libraries)
endif()
