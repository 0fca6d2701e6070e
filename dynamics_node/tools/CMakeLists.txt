# Command-line tools of the contact and track libraries (issue 3).
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 CONFIG REQUIRED)
endif()

add_library(railcosim_tool_support STATIC CliParsing.cpp)
target_include_directories(railcosim_tool_support PUBLIC ${PROJECT_SOURCE_DIR})
railcosim_warnings(railcosim_tool_support)

add_executable(railcosim-contact ContactTool.cpp)
target_link_libraries(railcosim-contact PRIVATE railcosim_contact railcosim_tool_support
                                                CLI11::CLI11)
railcosim_warnings(railcosim-contact)

add_executable(railcosim-track TrackTool.cpp)
target_link_libraries(railcosim-track PRIVATE railcosim_track railcosim_dynamics_io CLI11::CLI11)
railcosim_warnings(railcosim-track)
