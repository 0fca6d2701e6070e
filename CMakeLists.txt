cmake_minimum_required(VERSION 3.22)
project(railcosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAILCOSIM_BUILD_TESTS "Build the test suite" ON)
option(RAILCOSIM_BUILD_BENCH "Build the benchmarks" ON)

# Warnings for our own code only (generated IDL code is compiled without -Werror).
set(RAILCOSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                       -Woverloaded-virtual)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Git description baked into run.json so every result says which code produced it.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE RAILCOSIM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT RAILCOSIM_GIT_DESCRIBE)
  set(RAILCOSIM_GIT_DESCRIBE "unknown")
endif()

# Helper: apply project warnings to a target of ours.
function(railcosim_warnings target)
  target_compile_options(${target} PRIVATE ${RAILCOSIM_WARNINGS})
endfunction()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Test and benchmark frameworks are found before the node folders, which add their own tests.
if(RAILCOSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Every ctest run keeps the contact-table start-up cache (RAILCOSIM_CACHE_DIR, docs/contact.md
  # §3) in the build tree, never in the user's home: ctest includes this file before it starts
  # a test, and the tests inherit its environment. Tests pass with the folder empty or full
  # (a read table is bit-identical); delete it to test a cold start.
  set(RAILCOSIM_TEST_CACHE_DIR ${CMAKE_BINARY_DIR}/test-cache)
  file(WRITE ${CMAKE_BINARY_DIR}/RailcosimTestEnvironment.cmake
       "set(ENV{RAILCOSIM_CACHE_DIR} \"${RAILCOSIM_TEST_CACHE_DIR}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_BINARY_DIR}/RailcosimTestEnvironment.cmake)
endif()
if(RAILCOSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(coupler_node)
add_subdirectory(fluid_node)
add_subdirectory(dynamics_node)
add_subdirectory(examples/verification)
add_subdirectory(simple_dynamics_node)
add_subdirectory(conformance)
add_subdirectory(monitor)
add_subdirectory(openfoam_fluid_node)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RAILCOSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
