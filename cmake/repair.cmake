# repair: the loop from a failure to a swapped patch or an operator call, shared by the
# headless runner and the ROS trigger (agent pipeline, verification, re-asks, budget).
add_library(p2p_repair STATIC
  src/repair/failure_context.cpp
  src/repair/incident_budget.cpp
  src/repair/repair_loop.cpp)
target_link_libraries(p2p_repair PUBLIC p2p_agents p2p_verify p2p_library p2p_nav nlohmann_json::nlohmann_json)

p2p_add_gtest(test_repair SOURCES test/repair/test_repair.cpp test/agents/fake_server.cpp
  LIBS p2p_repair p2p_agents_bt p2p_offline PkgConfig::CPP_HTTPLIB gtest_main)
