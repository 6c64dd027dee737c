# monitor: a Groot2 monitor server of a running tree (BehaviorTree.CPP's Groot2Publisher
# protocol over ZMQ), ROS-free.
pkg_check_modules(LIBZMQ REQUIRED IMPORTED_TARGET libzmq)
find_package(nlohmann_json 3 REQUIRED)

add_library(p2p_monitor src/monitor/groot_client.cpp src/monitor/groot_protocol.cpp
  src/monitor/groot_server.cpp)
target_link_libraries(p2p_monitor PUBLIC p2p_bt nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::LIBZMQ Threads::Threads)

p2p_add_gtest(test_monitor SOURCES test/monitor/test_groot_server.cpp
  LIBS p2p_monitor gtest_main)
