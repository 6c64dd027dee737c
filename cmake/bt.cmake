# Behavior-tree engine (ROS-free): library, demo, tests, benchmarks.
file(GLOB P2P_BT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/controls/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/decorators/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/leaves/*.cpp)
add_library(p2p_bt ${P2P_BT_SOURCES})
target_link_libraries(p2p_bt PRIVATE PkgConfig::TINYXML2)

add_executable(p2p_bt_demo src/bt/tools/bt_demo.cpp)
target_link_libraries(p2p_bt_demo p2p_bt)
target_compile_definitions(p2p_bt_demo PRIVATE P2P_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS p2p_bt_demo RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

file(GLOB P2P_BT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/bt/*.cpp)
p2p_add_gtest(test_bt SOURCES ${P2P_BT_TEST_SOURCES} LIBS p2p_bt gtest_main)

p2p_add_benchmark(bench_bt SOURCES bench/bt/bench_bt.cpp LIBS p2p_bt)
