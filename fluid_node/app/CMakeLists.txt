# railcosim_fluid_app: model factory from a case and the standalone runner.
add_library(railcosim_fluid_app STATIC
  MakeFluidModel.cpp
  StandaloneRunner.cpp)
target_link_libraries(railcosim_fluid_app PUBLIC railcosim_fluid_config railcosim_fluid_core
                                          PRIVATE railcosim_io)
railcosim_warnings(railcosim_fluid_app)
