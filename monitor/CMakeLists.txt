# railcosim-monitor: the live command-line monitor of a run (docs/monitor.md), and the tests of
# the monitor and of launch_scripts/plot_results.py (docs/plots.md).

add_library(railcosim_monitor STATIC
  ChannelTap.cpp
  CommandLimits.cpp
  EchoCommand.cpp
  FieldPath.cpp
  FieldValue.cpp
  HzCommand.cpp
  IntervalStats.cpp
  MessageFields.cpp
  MonitorOptions.cpp
  MonitorSession.cpp
  NodeTable.cpp
  NodesCommand.cpp
  TopCommand.cpp
  TopFeed.cpp
  TopView.cpp
  TopicTable.cpp
  TopicsCommand.cpp)
target_include_directories(railcosim_monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcosim_monitor PUBLIC railcosim_dds railcosim_config)
railcosim_warnings(railcosim_monitor)

add_executable(railcosim-monitor main.cpp)
target_link_libraries(railcosim-monitor PRIVATE railcosim_monitor railcosim_app CLI11::CLI11)
railcosim_warnings(railcosim-monitor)

if(RAILCOSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
