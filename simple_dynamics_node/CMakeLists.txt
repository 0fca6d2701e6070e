# simple_dynamics_node: the worked example of swapping in your own dynamics node. It is written
# against docs/protocol.md and the generated IDL types only (railcosim_idl); it does not use
# common/dds, common/app or the coupler (docs/writing-a-node.md).
#   simple_dynamics_model   car bodies, suspension, track input, CVODE (Eigen, SUNDIALS)
#   simple_dynamics_config  case section -> validated settings (yaml-cpp)
#   simple_dynamics_node    DDS protocol adapter and main (Fast DDS, CLI11, spdlog)

add_library(simple_dynamics_model STATIC
  model/CarBodySuspension.cpp
  model/CsvIrregularity.cpp
  model/CvodeIntegrator.cpp
  model/HarmonicIrregularity.cpp
  model/ModelFactory.cpp
  model/SimpleTrainModel.cpp
  model/StateFile.cpp)
target_include_directories(simple_dynamics_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simple_dynamics_model PUBLIC Eigen3::Eigen SUNDIALS::cvode
                                                   SUNDIALS::nvecserial)
railcosim_warnings(simple_dynamics_model)

add_library(simple_dynamics_config STATIC config/BoundedInput.cpp config/SettingsReader.cpp)
target_include_directories(simple_dynamics_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simple_dynamics_config PUBLIC simple_dynamics_model yaml-cpp)
railcosim_warnings(simple_dynamics_config)

add_executable(simple_dynamics_node
  main.cpp
  app/CommandLine.cpp
  app/TeardownBound.cpp
  dds/NodeParticipant.cpp
  dds/ProtocolAdapter.cpp
  dds/StatusHeartbeat.cpp)
target_include_directories(simple_dynamics_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simple_dynamics_node PRIVATE simple_dynamics_config railcosim_idl
                                                   CLI11::CLI11 spdlog::spdlog Threads::Threads)
railcosim_warnings(simple_dynamics_node)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
