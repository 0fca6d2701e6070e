# Shared code of all nodes, in three layers (CMake enforces that core never sees DDS or yaml-cpp):
#   railcosim_core   plain structs and model interfaces (Eigen only)
#   railcosim_io     result files of the standalone runners (standard library only)
#   railcosim_config YAML case handling with validated access (yaml-cpp)
#   railcosim_dds    Fast DDS participants, typed readers/writers, node scaffolding
#   railcosim_app    command line and logging shared by the executables

add_library(railcosim_core STATIC
  core/BodySets.cpp
  core/StateWriter.cpp
  core/StateReader.cpp
  core/StateFile.cpp
  core/WriteAll.cpp)
target_include_directories(railcosim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_core PUBLIC Eigen3::Eigen)
railcosim_warnings(railcosim_core)

add_library(railcosim_io STATIC
  io/OpenCsv.cpp)
target_include_directories(railcosim_io PUBLIC ${PROJECT_SOURCE_DIR})
railcosim_warnings(railcosim_io)

add_library(railcosim_config STATIC
  config/Bounds.cpp
  config/BoundedFile.cpp
  config/CaseKey.cpp
  config/CaseSchema.cpp
  config/ConfigNode.cpp
  config/Excerpt.cpp
  config/SharedCaseReader.cpp
  config/YamlStructureCheck.cpp
  config/CaseDocument.cpp
  config/CaseOverrides.cpp
  config/CaseFingerprint.cpp)
target_include_directories(railcosim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_config PUBLIC yaml-cpp railcosim_core)
railcosim_warnings(railcosim_config)

add_library(railcosim_dds STATIC
  dds/AnswerThread.cpp
  dds/Participant.cpp
  dds/StatusPublisher.cpp
  dds/PeerDirectory.cpp
  dds/TrustedSenders.cpp
  dds/SecurityFiles.cpp
  dds/MessageConversion.cpp
  dds/SolverNode.cpp)
target_include_directories(railcosim_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_dds PUBLIC railcosim_core railcosim_idl spdlog::spdlog Threads::Threads)
# DDS-Security files are checked with OpenSSL before the plugins see them (dds/SecurityFiles).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(railcosim_dds PRIVATE OpenSSL::Crypto)
target_compile_definitions(railcosim_dds PRIVATE
  RAILCOSIM_PROFILES_FILE="${CMAKE_CURRENT_SOURCE_DIR}/profiles/railcosim_profiles.xml")
railcosim_warnings(railcosim_dds)

add_library(railcosim_app STATIC
  app/ExitWatchdog.cpp
  app/NodeOptions.cpp
  app/ReportErrors.cpp)
target_include_directories(railcosim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_app PUBLIC railcosim_dds railcosim_config CLI11::CLI11 spdlog::spdlog)
railcosim_warnings(railcosim_app)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
