# railcosim_dynamics_config: the `dynamics` case section and the vehicle parameter file ->
# validated TrainSpec / DynamicsSettings (yaml-cpp through railcosim_config).
add_library(railcosim_dynamics_config STATIC
  VehicleFileReader.cpp
  DynamicsCaseReader.cpp)
target_include_directories(railcosim_dynamics_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_dynamics_config PUBLIC railcosim_vehicle railcosim_dynamics_io
                                                        railcosim_config)
railcosim_warnings(railcosim_dynamics_config)
