# coupler_node: core (time loop, acceleration, checkpoint store; no DDS/YAML), output (the
# results folder), config (case -> settings), dds (transport over the topics, the run), app
# (command line) and main.

add_library(railcosim_coupler_core STATIC
  core/CouplerSettings.cpp
  core/ConstantRelaxation.cpp
  core/AitkenAcceleration.cpp
  core/IQNILSAcceleration.cpp
  core/BlockScaling.cpp
  core/ConvergenceMeasure.cpp
  core/DivergenceMonitor.cpp
  core/Predictor.cpp
  core/CouplingScheme.cpp
  core/CheckedAppendFile.cpp
  core/AtomicFile.cpp
  core/SpaceReserve.cpp
  core/CheckpointStore.cpp)
target_include_directories(railcosim_coupler_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_coupler_core PUBLIC railcosim_core)
railcosim_warnings(railcosim_coupler_core)

# The results folder of a run (I/O): the coupling maths in core does not depend on it.
add_library(railcosim_coupler_output STATIC output/ResultsWriter.cpp)
target_link_libraries(railcosim_coupler_output PUBLIC railcosim_coupler_core)
railcosim_warnings(railcosim_coupler_output)

add_library(railcosim_coupler_config STATIC config/CouplerConfigReader.cpp)
target_link_libraries(railcosim_coupler_config PUBLIC railcosim_coupler_core railcosim_config)
railcosim_warnings(railcosim_coupler_config)

# --check validates the whole case through the readers of the nodes in this build.
add_library(railcosim_case_check STATIC config/WholeCaseCheck.cpp)
target_link_libraries(railcosim_case_check PUBLIC railcosim_config railcosim_fluid_config
                                                  railcosim_dynamics_config railcosim_verification
                                                  railcosim_openfoam_config
                                                  simple_dynamics_config)
railcosim_warnings(railcosim_case_check)

add_library(railcosim_coupler_dds STATIC
  dds/DdsCouplingTransport.cpp
  dds/CheckpointCoordinator.cpp
  dds/CouplerEndpoints.cpp
  dds/RunManifest.cpp
  dds/NodeRendezvous.cpp
  dds/ChannelCollector.cpp
  dds/ProgressLine.cpp
  dds/CouplerApp.cpp)
target_link_libraries(railcosim_coupler_dds PUBLIC railcosim_coupler_core railcosim_coupler_output
                                                   railcosim_dds
                                                   nlohmann_json::nlohmann_json)
target_compile_definitions(railcosim_coupler_dds PRIVATE
  RAILCOSIM_VERSION="${PROJECT_VERSION}" RAILCOSIM_GIT="${RAILCOSIM_GIT_DESCRIBE}")
railcosim_warnings(railcosim_coupler_dds)

add_executable(coupler_node main.cpp app/CommandLine.cpp)
target_link_libraries(coupler_node PRIVATE railcosim_coupler_dds railcosim_coupler_config
                                           railcosim_case_check railcosim_app)
railcosim_warnings(coupler_node)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
