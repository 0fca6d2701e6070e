# Tests of the shared libraries. PeerDirectory and the writer QoS are tested over DDS inside one
# process (their participants on a random domain); the support headers of tests/ give the domain.
add_executable(railcosim_common_tests PeerDirectoryTest.cpp WriterQosTest.cpp)
target_include_directories(railcosim_common_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_common_tests PRIVATE railcosim_dds GTest::gtest_main)
target_compile_definitions(railcosim_common_tests PRIVATE RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
railcosim_warnings(railcosim_common_tests)
gtest_discover_tests(railcosim_common_tests TEST_PREFIX "common." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120)

# Unit tests of common/ that were in tests/unit: they keep their ctest names (the
# gtest names, no prefix).
add_executable(railcosim_common_unit_tests
  CaseDocumentTest.cpp
  ConfigNodeTest.cpp
  ExitWatchdogTest.cpp
  InputLimitsTest.cpp
  TrustedSendersTest.cpp)
target_link_libraries(railcosim_common_unit_tests PRIVATE railcosim_app railcosim_config railcosim_dds
                                                          GTest::gtest_main)
target_compile_definitions(railcosim_common_unit_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
railcosim_warnings(railcosim_common_unit_tests)
gtest_discover_tests(railcosim_common_unit_tests DISCOVERY_TIMEOUT 60)
