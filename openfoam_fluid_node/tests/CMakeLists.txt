# OpenFOAM tests: real solver runs on tiny cases, alone and coupled over DDS (label openfoam).
add_executable(railcosim_openfoam_tests FoamLibraryRunTest.cpp FoamCoupledRunTest.cpp
                                        FoamTrainCaseTest.cpp FoamRestartTest.cpp
                                        FolderDigestTest.cpp ../bridge/FolderDigest.cpp)
target_include_directories(railcosim_openfoam_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_openfoam_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(railcosim_openfoam_tests PRIVATE
  RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAILCOSIM_FOAM_LIBDIR="${RAILCOSIM_FOAM_LIBDIR}"
  RAILCOSIM_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
railcosim_warnings(railcosim_openfoam_tests)
# The coupled tests run the coupler, the analytic structure node of examples/verification,
# dynamics_node and the case generator.
add_dependencies(railcosim_openfoam_tests railcosim_foam_lib coupler_node
                 verification_structure_node dynamics_node openfoam_generate_case
                 openfoam_restart_point)
gtest_discover_tests(railcosim_openfoam_tests TEST_PREFIX "openfoam." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS openfoam TIMEOUT 300)
