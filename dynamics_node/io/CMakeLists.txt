# railcosim_dynamics_io: file formats of the dynamics node (issue 17: file reading is kept out of
# the physics core, which takes plain data). No yaml-cpp.
add_library(railcosim_dynamics_io STATIC
  IrregularityCsv.cpp
  ContactTableCache.cpp)
target_include_directories(railcosim_dynamics_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_dynamics_io PUBLIC railcosim_track railcosim_contact railcosim_core)
railcosim_warnings(railcosim_dynamics_io)
