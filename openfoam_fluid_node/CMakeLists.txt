# openfoam_fluid_node: the fluid role on OpenFOAM (issue #11, docs/openfoam.md).
# Its OpenFOAM library is built with wmake against the header tree that
# launch_scripts/setup_openfoam.sh prepares; without that tree the folder is skipped.
# The case reader has no OpenFOAM dependency: the coupler's --check uses it on every build.
add_subdirectory(config)
target_include_directories(railcosim_openfoam_config PUBLIC ${PROJECT_SOURCE_DIR})
add_subdirectory(generator)

set(RAILCOSIM_OPENFOAM_AREA "${PROJECT_SOURCE_DIR}/.openfoam" CACHE PATH
    "Folder with the OpenFOAM-v1912 source tree of launch_scripts/setup_openfoam.sh")
find_program(RAILCOSIM_RHOPIMPLEFOAM rhoPimpleFoam)
if(NOT EXISTS "${RAILCOSIM_OPENFOAM_AREA}/OpenFOAM-v1912/.railcosim-lninclude-v2"
   OR NOT RAILCOSIM_RHOPIMPLEFOAM)
  message(STATUS "openfoam_fluid_node: skipped (no OpenFOAM headers in ${RAILCOSIM_OPENFOAM_AREA} "
                 "or no solvers; run launch_scripts/setup_openfoam.sh)")
  return()
endif()

set(RAILCOSIM_FOAM_LIBDIR ${CMAKE_BINARY_DIR}/lib/openfoam)

# Our C++17 side of the coupling (dds::SolverNode on a thread), a shared library that the wmake
# library links; the static libraries it pulls in must be position independent for that.
set_target_properties(railcosim_core railcosim_config railcosim_dds railcosim_app railcosim_idl
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(railcosim_foam_bridge SHARED
  bridge/CouplingBridge.cpp
  bridge/FolderDigest.cpp
  bridge/RendezvousFluidModel.cpp
  bridge/StepRendezvous.cpp
  bridge/TimeFolderRecords.cpp)
target_include_directories(railcosim_foam_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_foam_bridge PRIVATE railcosim_app railcosim_dds railcosim_config
                                                    railcosim_core)
set_target_properties(railcosim_foam_bridge PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAILCOSIM_FOAM_LIBDIR})
railcosim_warnings(railcosim_foam_bridge)
set(RAILCOSIM_FOAM_LIB ${RAILCOSIM_FOAM_LIBDIR}/librailcosimFoam.so)
set(foam_sources foam/Make/files foam/Make/options foam/RailcosimLoads.H foam/RailcosimLoads.C
                 foam/StepCheckpoint.H foam/StepCheckpoint.C foam/RailcosimCoupling.H
                 foam/RailcosimCoupling.C foam/RailcosimCarMotion.H foam/RailcosimCarMotion.C
                 foam/RailcosimNominalPath.H
                 bridge/CouplingBridge.hpp bridge/BridgeCommand.hpp bridge/FolderDigest.hpp
                 bridge/TimeFolderCheckpoint.hpp)
list(TRANSFORM foam_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_custom_command(
  OUTPUT ${RAILCOSIM_FOAM_LIB}
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/build_foam_lib.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/foam ${CMAKE_CURRENT_BINARY_DIR}/foam ${RAILCOSIM_FOAM_LIBDIR}
          ${RAILCOSIM_OPENFOAM_AREA}
  DEPENDS ${foam_sources} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/build_foam_lib.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/scripts/foam_env.sh railcosim_foam_bridge
  COMMENT "wmake libso: librailcosimFoam.so"
  VERBATIM)
add_custom_target(railcosim_foam_lib ALL DEPENDS ${RAILCOSIM_FOAM_LIB})

# Where a restarted node's OpenFOAM run starts (openfoam_fluid_node runs it first).
add_executable(openfoam_restart_point restart/main.cpp restart/RestartPoint.cpp
                                      bridge/TimeFolderRecords.cpp bridge/FolderDigest.cpp)
target_include_directories(openfoam_restart_point PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(openfoam_restart_point PRIVATE railcosim_app CLI11::CLI11
                                                     railcosim_dds railcosim_config railcosim_core)
railcosim_warnings(openfoam_restart_point)

# The node command run_case.sh starts (bin/openfoam_fluid_node).
set(RAILCOSIM_SOURCE_DIR ${PROJECT_SOURCE_DIR})
configure_file(scripts/openfoam_fluid_node.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/openfoam_fluid_node
               @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
               GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
