# runner: the headless scenario runner (p2p_run_scenario): in-process navigation, the agent
# pipeline over HTTP, the run folder.
add_library(p2p_runner STATIC
  src/runner/endpoint.cpp
  src/runner/run_record.cpp
  src/runner/scenario_runner.cpp
  src/runner/top_down_view.cpp)
target_link_libraries(p2p_runner PUBLIC p2p_repair p2p_nav_in_process p2p_agents_bt p2p_offline
                      p2p_package PRIVATE opencv_imgcodecs opencv_imgproc)

add_executable(p2p_run_scenario src/tools/run_scenario_main.cpp)
target_link_libraries(p2p_run_scenario p2p_runner)
install(TARGETS p2p_run_scenario RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

p2p_add_gtest(test_runner SOURCES test/runner/test_scenario_runner.cpp test/agents/fake_server.cpp
  LIBS p2p_runner PkgConfig::CPP_HTTPLIB gtest_main)

p2p_add_benchmark(bench_runner SOURCES bench/runner/bench_runner.cpp LIBS p2p_runner)

# The tools run as a user runs them, from other working folders than the package's.
p2p_add_gtest(test_tool_paths SOURCES test/tools/test_tool_paths.cpp LIBS gtest_main)
if(TARGET test_tool_paths)
  add_dependencies(test_tool_paths p2p_agents_command p2p_run_scenario)
  target_compile_definitions(test_tool_paths PRIVATE
    P2P_AGENTS="$<TARGET_FILE:p2p_agents_command>"
    P2P_RUN_SCENARIO="$<TARGET_FILE:p2p_run_scenario>")
endif()

p2p_add_gtest(test_shipped_yaml SOURCES test/runner/test_shipped_yaml.cpp LIBS p2p_runner gtest_main)
