# offline: the rule-based reference backend (classical vision + rules, no neural model)
# behind an OpenAI-compatible server, and the `p2p_offline_agents` command.

add_library(p2p_offline STATIC
  src/offline/backend.cpp
  src/offline/rules.cpp
  src/offline/scene_vision.cpp)
target_link_libraries(p2p_offline
  PUBLIC p2p_agents p2p_sim PkgConfig::CPP_HTTPLIB
  PRIVATE opencv_imgproc opencv_imgcodecs)

# The backend without ROS; the ROS node of the same backend is `offline_agents`.
add_executable(p2p_offline_agents src/tools/offline_agents_main.cpp)
target_link_libraries(p2p_offline_agents p2p_offline)
install(TARGETS p2p_offline_agents RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

p2p_add_gtest(test_offline_vision
  SOURCES test/offline/test_vision.cpp test/offline/rendered_frames.cpp
  LIBS p2p_offline gtest_main)

p2p_add_gtest(test_offline_e2e
  SOURCES test/offline/test_offline_e2e.cpp test/offline/rendered_frames.cpp
  LIBS p2p_offline p2p_agents_bt p2p_nav gtest_main)
p2p_add_benchmark(bench_agents
  SOURCES bench/agents/bench_agents.cpp test/offline/rendered_frames.cpp
  LIBS p2p_offline p2p_agents_bt p2p_nav)

# The commands themselves, as separate processes over loopback HTTP.
p2p_add_gtest(test_offline_commands SOURCES test/offline/test_offline_commands.cpp
  LIBS nlohmann_json::nlohmann_json gtest_main)
if(TARGET test_offline_commands)
  target_compile_definitions(test_offline_commands PRIVATE
    P2P_OFFLINE_AGENTS_BIN="$<TARGET_FILE:p2p_offline_agents>"
    P2P_AGENTS_BIN="$<TARGET_FILE:p2p_agents_command>")
  add_dependencies(test_offline_commands p2p_offline_agents p2p_agents_command)
endif()
