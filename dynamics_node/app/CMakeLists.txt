# railcosim_dynamics_app: model factory from a case, standalone and modal runners.
add_library(railcosim_dynamics_app STATIC
  CriticalSpeedRunner.cpp
  MakeDynamicsModel.cpp
  StandaloneRunner.cpp)
target_link_libraries(railcosim_dynamics_app PUBLIC railcosim_dynamics_config PRIVATE railcosim_io
                                                                              spdlog::spdlog)
railcosim_warnings(railcosim_dynamics_app)
