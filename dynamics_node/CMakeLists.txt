# dynamics_node: vehicle-track dynamics. Sub-folders are added as they land.
foreach(sub core io tools config dds app tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# The node executable: standalone, modal, check and DDS modes (issue 4).
if(TARGET railcosim_dynamics_app)
  add_executable(dynamics_node main.cpp)
  target_link_libraries(dynamics_node PRIVATE railcosim_dynamics_app railcosim_app railcosim_case_check CLI11::CLI11)
  railcosim_warnings(dynamics_node)
endif()
