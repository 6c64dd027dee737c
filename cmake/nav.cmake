# nav: the navigation leaves over the abstract nav::Services (p2p_nav), and the in-process
# Services over the simulator, planner and controller with the episode runner
# (p2p_nav_in_process).
add_library(p2p_nav STATIC
  src/nav/services.cpp
  src/nav/port_types.cpp
  src/nav/register_nodes.cpp
  src/nav/catalog.cpp
  src/nav/leaves/leaf_support.cpp
  src/nav/leaves/planning_leaves.cpp
  src/nav/leaves/follow_path.cpp
  src/nav/leaves/drive_leaves.cpp
  src/nav/leaves/car_leaves.cpp
  src/nav/leaves/goal_conditions.cpp
  src/nav/leaves/perception_conditions.cpp
  src/nav/leaves/lane_leaves.cpp
  src/nav/leaves/pass_obstacle.cpp
  src/nav/road_perception.cpp
  src/nav/grounded_context.cpp
  src/nav/navigation_settings.cpp)
target_link_libraries(p2p_nav PUBLIC p2p_bt p2p_planning p2p_perception)

# Writes trees/catalog.xml: `rosrun prompts_to_pavement p2p_catalog trees/catalog.xml`.
add_executable(p2p_catalog src/tools/catalog_main.cpp)
target_link_libraries(p2p_catalog p2p_nav)
install(TARGETS p2p_catalog RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

p2p_add_gtest(test_nav_leaves SOURCES test/nav/test_leaves.cpp LIBS p2p_nav gtest_main)
p2p_add_gtest(test_nav_catalog SOURCES test/nav/test_catalog.cpp LIBS p2p_nav gtest_main)
p2p_add_gtest(test_nav_road_perception SOURCES test/nav/test_road_perception.cpp
  LIBS p2p_nav gtest_main)
p2p_add_gtest(test_nav_grounded_context SOURCES test/nav/test_grounded_context.cpp
  LIBS p2p_nav gtest_main)
p2p_add_gtest(test_nav_navigation_settings SOURCES test/nav/test_navigation_settings.cpp
  LIBS p2p_nav gtest_main)

add_library(p2p_nav_in_process STATIC
  src/nav/in_process_services.cpp
  src/nav/episode.cpp)
target_link_libraries(p2p_nav_in_process PUBLIC p2p_nav p2p_sim p2p_planning p2p_control)

p2p_add_gtest(test_nav_in_process_services SOURCES test/nav/test_in_process_services.cpp
  LIBS p2p_nav_in_process gtest_main)
p2p_add_gtest(test_nav_baseline_tree SOURCES test/nav/test_baseline_tree.cpp
  LIBS p2p_nav_in_process gtest_main)
