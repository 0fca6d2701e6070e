# Unit tests of the coupler's core and config added by #17 (no DDS), ctest prefix coupler.
add_executable(railcosim_coupler_tests
  ConvergenceMeasureTest.cpp
  DivergenceMonitorTest.cpp
  BlockScalingTest.cpp
  CouplerConfigReaderTest.cpp)
# tests/ holds the support headers (file-size limit, fresh folders).
target_include_directories(railcosim_coupler_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_coupler_tests PRIVATE railcosim_coupler_config
                                                      railcosim_coupler_core GTest::gtest_main)
target_compile_definitions(railcosim_coupler_tests PRIVATE RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
railcosim_warnings(railcosim_coupler_tests)
gtest_discover_tests(railcosim_coupler_tests TEST_PREFIX "coupler." DISCOVERY_TIMEOUT 60)

# Unit tests of coupler_node/ that were in tests/unit (ResultsWriterTest among them): they keep
# their ctest names (the gtest names, no prefix).
add_executable(railcosim_coupler_unit_tests
  AccelerationTest.cpp
  ResultsWriterTest.cpp
  CheckedAppendFileTest.cpp
  CheckpointStoreTest.cpp
  CouplingSchemeTest.cpp
  PredictorTest.cpp
  RestartStateTest.cpp
  SharedCaseTest.cpp)
target_link_libraries(railcosim_coupler_unit_tests PRIVATE railcosim_coupler_config
                                                           railcosim_coupler_core
                                                           railcosim_coupler_output
                                                           railcosim_case_check
                                                           railcosim_verification
                                                           GTest::gtest_main)
target_compile_definitions(railcosim_coupler_unit_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
railcosim_warnings(railcosim_coupler_unit_tests)
gtest_discover_tests(railcosim_coupler_unit_tests DISCOVERY_TIMEOUT 60)
