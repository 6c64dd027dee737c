# world: road and lanes, obstacles, occupancy grid, scenario and vehicle files (yaml-cpp).
find_package(yaml-cpp REQUIRED)
add_library(p2p_world STATIC
  src/world/yaml_reader.cpp
  src/world/goal_rules.cpp
  src/world/road.cpp
  src/world/obstacle.cpp
  src/world/occupancy_grid.cpp
  src/world/collision.cpp
  src/world/scenario.cpp
  src/world/scenario_writer.cpp
  src/world/vehicle.cpp)
target_link_libraries(p2p_world PUBLIC p2p_geometry yaml-cpp)

p2p_add_gtest(test_world_scenario SOURCES test/world/test_scenario_loader.cpp
  LIBS p2p_world gtest_main)
p2p_add_gtest(test_world SOURCES test/world/test_world.cpp LIBS p2p_world gtest_main)
