# Process-level tests (real nodes over DDS), the forger and the fuzzers, all under ctest.
# Unit tests live beside their module (common/tests, coupler_node/tests, ...).

add_executable(railcosim_process_tests process/VerificationRunTest.cpp
                                       process/ReaderDirectHandlerTest.cpp
                                       process/ResultsFolderRunTest.cpp)
target_include_directories(railcosim_process_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_process_tests PRIVATE railcosim_verification railcosim_dds
                                                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(railcosim_process_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
railcosim_warnings(railcosim_process_tests)
# The processes under test must be built first.
add_dependencies(railcosim_process_tests coupler_node verification_fluid_node
                 verification_structure_node)
gtest_discover_tests(railcosim_process_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS process TIMEOUT 300)

# The paper's case with the three real nodes in every coupling mode (shortened window).
if(TARGET dynamics_node AND TARGET fluid_node)
  add_executable(railcosim_paper_case_tests process/PaperCaseRunTest.cpp)
  target_include_directories(railcosim_paper_case_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(railcosim_paper_case_tests PRIVATE nlohmann_json::nlohmann_json
                                                           GTest::gtest_main)
  target_compile_definitions(railcosim_paper_case_tests PRIVATE
    RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  railcosim_warnings(railcosim_paper_case_tests)
  add_dependencies(railcosim_paper_case_tests coupler_node fluid_node dynamics_node)
  gtest_discover_tests(railcosim_paper_case_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS process TIMEOUT 300)
endif()

# Checkpoint and restart (issue #15) with the three real nodes: killed runs restarted, extended
# runs, refused checkpoints.
if(TARGET dynamics_node AND TARGET fluid_node)
  add_executable(railcosim_restart_tests process/RestartRunTest.cpp)
  target_include_directories(railcosim_restart_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(railcosim_restart_tests PRIVATE nlohmann_json::nlohmann_json
                                                        GTest::gtest_main)
  target_compile_definitions(railcosim_restart_tests PRIVATE
    RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  railcosim_warnings(railcosim_restart_tests)
  add_dependencies(railcosim_restart_tests coupler_node fluid_node dynamics_node)
  gtest_discover_tests(railcosim_restart_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS process TIMEOUT 300)
endif()

# The structural rules of docs/architecture.md §2 (issue #17): one include root, physics cores
# free of DDS/yaml-cpp/CLI/logging and of other layers, one namespace per folder.
add_test(NAME architecture_rules
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/architecture/check_architecture.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_rules PROPERTIES LABELS unit TIMEOUT 60)

# Hostile case files (issue #13): a seeded fuzzer over the real cases and the named hazards, each
# run through every node's --check under a wall-time and a memory cap (python3 + PyYAML).
if(TARGET dynamics_node AND TARGET fluid_node)
  add_test(NAME case_fuzz
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/fuzz/case_fuzz.py
                   --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --count 1000 --budget 100
                   --keep ${CMAKE_BINARY_DIR}/case_fuzz_failures)
  set_tests_properties(case_fuzz PROPERTIES LABELS fuzz TIMEOUT 180)
  add_test(NAME named_hazards
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/fuzz/named_hazards.py
                   --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(named_hazards PROPERTIES LABELS fuzz TIMEOUT 60)
endif()

# Trust and DDS-Security (issue #14): a forger participant (tests/forge) and the process tests
# that run the verification case against it, a second node in a taken role, and secure runs.
add_executable(railcosim_forge forge/forge_main.cpp)
target_link_libraries(railcosim_forge PRIVATE railcosim_app railcosim_dds)
railcosim_warnings(railcosim_forge)
add_executable(railcosim_trust_tests process/TrustRunTest.cpp process/SecureRunTest.cpp)
target_include_directories(railcosim_trust_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_trust_tests PRIVATE railcosim_dds GTest::gtest_main)
target_compile_definitions(railcosim_trust_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
railcosim_warnings(railcosim_trust_tests)
add_dependencies(railcosim_trust_tests railcosim_forge coupler_node verification_fluid_node
                 verification_structure_node railcosim-monitor railcosim-conformance
                 simple_dynamics_node)
gtest_discover_tests(railcosim_trust_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS process TIMEOUT 300)
