# Unit tests of the contact/track libraries (issue 3). No DDS, no yaml-cpp.
if(RAILCOSIM_BUILD_TESTS)

  add_executable(railcosim_contact_tests
    S1002WheelTest.cpp
    Rail60E1Test.cpp
    PointProfileTest.cpp
    ContactGeometryTest.cpp
    HertzContactTest.cpp
    KalkerCoefficientsTest.cpp
    FastsimTest.cpp
    CreepageTest.cpp
    ContactTableTest.cpp
    WheelRailContactTest.cpp)
  target_link_libraries(railcosim_contact_tests PRIVATE railcosim_contact GTest::gtest_main)
  railcosim_warnings(railcosim_contact_tests)
  gtest_discover_tests(railcosim_contact_tests TEST_PREFIX "contact." DISCOVERY_TIMEOUT 30)
endif()

if(RAILCOSIM_BUILD_TESTS)
  add_executable(railcosim_track_tests
    IrregularityGeneratorTest.cpp
    TrackIrregularityTest.cpp
    MovingTrackSectionTest.cpp)
  target_link_libraries(railcosim_track_tests PRIVATE railcosim_track railcosim_dynamics_io
                                                      GTest::gtest_main)
  railcosim_warnings(railcosim_track_tests)
  gtest_discover_tests(railcosim_track_tests TEST_PREFIX "track." DISCOVERY_TIMEOUT 30)
endif()

# Process-level tests of the command-line tools: valid runs print the documented CSV, invalid
# input gives a one-line error naming the option and a non-zero exit.
if(RAILCOSIM_BUILD_TESTS AND TARGET railcosim-contact AND TARGET railcosim-track)
  function(railcosim_tool_test name rc regex)
    add_test(NAME tool.${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${regex}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/RunTool.cmake)
  endfunction()
  set(_c $<TARGET_FILE:railcosim-contact>)
  set(_t $<TARGET_FILE:railcosim-track>)
  railcosim_tool_test(contact.geometry_centred 0
    "y_mm,roll_rad,dz_mm,r_left_mm,r_right_mm,delta_r_mm,gamma_left_rad,gamma_right_rad,contact_left_wheel_mm,contact_right_wheel_mm,contact_left_rail_mm,contact_right_rail_mm,points_left,points_right\n0.0000,0.000000000e\\+00,[-0-9.]+,459.907001,459.907001,0.000000,"
    ${_c} geometry --wheel s1002 --rail 60e1 --inclination 1/40 --gauge-mm 1435
    --flange-back-mm 1360 --r0-mm 460 --y-mm 0)
  railcosim_tool_test(contact.conicity 0 "amplitude_mm,conicity\n3.0000,0.1[0-9]+"
    ${_c} conicity --amplitude-mm 3)
  railcosim_tool_test(contact.creep_saturates 0 "fx_n,fy_n,mz_nm\n-1.80[0-9]+e\\+04"
    ${_c} creep --model she --a-mm 6 --b-mm 4 --fn-n 60000 --mu 0.3 --g-gpa 82 --nu 0.28
    --xi 0.5 --eta 0 --phi-per-m 0)
  railcosim_tool_test(contact.bad_gauge nonzero "--gauge-mm" ${_c} geometry --gauge-mm 5)
  railcosim_tool_test(contact.bad_inclination nonzero "--inclination" ${_c} geometry
    --inclination 2/40)
  railcosim_tool_test(contact.bad_range nonzero "--y-mm" ${_c} geometry --y-mm 1:x:1)
  railcosim_tool_test(contact.bad_wheel nonzero "wheel profile 'nosuch'" ${_c} geometry
    --wheel nosuch)
  railcosim_tool_test(contact.bad_model nonzero "--model" ${_c} creep --model magic)
  railcosim_tool_test(track.generate 0 "x_m,vertical_m,alignment_m,crosslevel_m,gauge_m\n0.000000,"
    ${_t} generate --spectrum german-high --length-m 200 --dx-m 0.25 --seed 3)
  railcosim_tool_test(track.bad_dx nonzero "Nyquist" ${_t} generate --dx-m 0.8)
  railcosim_tool_test(track.bad_spectrum nonzero "--spectrum" ${_t} generate --spectrum flat)
  railcosim_tool_test(track.missing_file nonzero "cannot be opened" ${_t} psd /nonexistent.csv)
endif()

# Vehicle model, case reader and node (issue 4). No DDS.
if(RAILCOSIM_BUILD_TESTS AND TARGET railcosim_dynamics_app)
  add_executable(railcosim_dynamics_tests
    TrainDynamicsModelTest.cpp
    CarStatisticsTest.cpp
    SafetyAssessmentTest.cpp
    KlingelTest.cpp
    WickensWheelsetTest.cpp
    ModalAnalysisTest.cpp
    SlabTrackModelTest.cpp
    CriticalSpeedRunnerTest.cpp
    DynamicsCaseReaderTest.cpp
    ContactTableCacheTest.cpp
    MultibodySystemTest.cpp
    ArkodeIntegratorTest.cpp)
  target_link_libraries(railcosim_dynamics_tests PRIVATE railcosim_dynamics_app GTest::gtest_main)
  target_compile_definitions(railcosim_dynamics_tests PRIVATE
                             RAILCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  railcosim_warnings(railcosim_dynamics_tests)
  gtest_discover_tests(railcosim_dynamics_tests TEST_PREFIX "dynamics." DISCOVERY_TIMEOUT 60)

  # Process level: the node's local modes and exit codes (0 valid, 2 user error naming the key).
  # dynamics_node is defined after this folder (dynamics_node/CMakeLists.txt); add_test resolves it.
  add_test(NAME dynamics.node_check_paper_case
             COMMAND dynamics_node --check ${PROJECT_SOURCE_DIR}/cases/paper/dynamics_standalone.yaml)
    add_test(NAME dynamics.node_check_malformed_case
             COMMAND sh -c "out=$(\"$1\" --check \"$2\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'dynamics.integrator.substeps'"
                     sh $<TARGET_FILE:dynamics_node> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_substeps.yaml)
    add_test(NAME dynamics.node_modal
             COMMAND sh -c "out=$(\"$1\" --modal \"$2\" --out \"$3\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 0 && echo \"$out\" | grep -q 'body bounce' && grep -q 'body pitch' \"$3/modes.csv\""
                     sh $<TARGET_FILE:dynamics_node> ${PROJECT_SOURCE_DIR}/cases/paper/dynamics_standalone.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/modal_out)
    # The contact-table start-up cache (docs/contact.md §3): a cold start builds and stores the
    # table, a warm one reads it, and both write the same modes (bit-identical table).
    add_test(NAME dynamics.node_contact_table_cache
             COMMAND sh -c "rm -rf \"$3\"; a=$(RAILCOSIM_CACHE_DIR=\"$3/cache\" \"$1\" --modal \"$2\" --out \"$3/cold\" 2>&1) && b=$(RAILCOSIM_CACHE_DIR=\"$3/cache\" \"$1\" --modal \"$2\" --out \"$3/warm\" 2>&1) || exit 1; echo \"$a\" | grep 'contact table'; echo \"$b\" | grep 'contact table'; echo \"$a\" | grep -q 'contact table built in .*stored in the cache' && echo \"$b\" | grep -q 'contact table read from the cache' && cmp \"$3/cold/modes.csv\" \"$3/warm/modes.csv\""
                     sh $<TARGET_FILE:dynamics_node> ${PROJECT_SOURCE_DIR}/cases/paper/dynamics_standalone.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/contact_table_cache)
    # --critical-speed: a short ramp writes its CSV; an inverted ramp is a user error (exit 2).
    add_test(NAME dynamics.node_critical_speed
             COMMAND sh -c "out=$(\"$1\" --critical-speed \"$2\" --start-kmh 300 --end-kmh 290 --deceleration 5 --out \"$3\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 0 && echo \"$out\" | grep -q 'critical speed' && head -1 \"$3/critical_speed.csv\" | grep -q 'time_s,speed_kmh,wheelset_amplitude_mm,body_amplitude_mm'"
                     sh $<TARGET_FILE:dynamics_node> ${CMAKE_CURRENT_SOURCE_DIR}/data/dynamics_short.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/critical_out)
    add_test(NAME dynamics.node_critical_speed_inverted_ramp
             COMMAND sh -c "out=$(\"$1\" --critical-speed \"$2\" --start-kmh 200 --end-kmh 300 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -- '--start-kmh'"
                     sh $<TARGET_FILE:dynamics_node> ${CMAKE_CURRENT_SOURCE_DIR}/data/dynamics_short.yaml)
    add_test(NAME dynamics.node_standalone
             COMMAND sh -c "\"$1\" --standalone \"$2\" --out \"$3\" && test $(wc -l < \"$3/head.csv\") -eq 52 && head -1 \"$3/tail.csv\" | grep -q 'tail_floor_mid_az_m_s2' && grep -q '^middle,' \"$3/summary.csv\""
                     sh $<TARGET_FILE:dynamics_node> ${CMAKE_CURRENT_SOURCE_DIR}/data/dynamics_short.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/standalone_out)
endif()
