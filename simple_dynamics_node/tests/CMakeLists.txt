# Unit tests of the simple dynamics model and its case reader (no DDS), and process tests of the
# node (its --check, and the swap: a coupled run with the real fluid node through run_case.sh).
add_executable(simple_dynamics_tests
  HarmonicIrregularityTest.cpp
  SettingsReaderTest.cpp
  SimpleTrainModelTest.cpp)
target_link_libraries(simple_dynamics_tests PRIVATE simple_dynamics_config GTest::gtest_main)
target_compile_definitions(simple_dynamics_tests PRIVATE RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
railcosim_warnings(simple_dynamics_tests)
gtest_discover_tests(simple_dynamics_tests TEST_PREFIX simple_dynamics. DISCOVERY_TIMEOUT 60)

add_executable(simple_dynamics_process_tests SimpleDynamicsProcessTest.cpp)
target_include_directories(simple_dynamics_process_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(simple_dynamics_process_tests PRIVATE nlohmann_json::nlohmann_json
                                                            GTest::gtest_main)
target_compile_definitions(simple_dynamics_process_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
railcosim_warnings(simple_dynamics_process_tests)
add_dependencies(simple_dynamics_process_tests simple_dynamics_node coupler_node fluid_node)
gtest_discover_tests(simple_dynamics_process_tests TEST_PREFIX simple_dynamics. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS process TIMEOUT 150)
