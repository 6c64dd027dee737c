# The ROS layer: node classes under src/ros/ (one library per node, so each node links only
# the core modules it wraps), their mains under src/nodes/, and the rostests.
find_package(std_srvs REQUIRED)
find_package(rosgraph_msgs REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# p2p_add_ros_node(<node> SOURCES <node class sources...> LIBS <core targets...>)
# Library p2p_ros_<node> and executable <node> from src/nodes/<node>_node.cpp.
function(p2p_add_ros_node node)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(p2p_ros_${node} ${ARG_SOURCES})
  target_link_libraries(p2p_ros_${node} PUBLIC p2p_ros ${ARG_LIBS})
  add_executable(${node}_node src/nodes/${node}_node.cpp)
  set_target_properties(${node}_node PROPERTIES OUTPUT_NAME ${node})
  target_link_libraries(${node}_node p2p_ros_${node})
  install(TARGETS ${node}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

# Conversions and the helpers every node shares.
add_library(p2p_ros
  src/ros/convert.cpp
  src/ros/lockstep.cpp
  src/ros/node_support.cpp
  src/ros/scan_costmap.cpp)
target_include_directories(p2p_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(p2p_ros PUBLIC p2p_sim p2p_planning p2p_nav ${catkin_LIBRARIES}
  Threads::Threads)
add_dependencies(p2p_ros ${PROJECT_NAME}_generate_messages_cpp)

# The trigger's input bounds, budgets and coalescing: ROS-free, tested without a roscore.
add_library(p2p_ros_trigger_policy src/ros/trigger_policy.cpp)
target_link_libraries(p2p_ros_trigger_policy PUBLIC p2p_repair)

p2p_add_ros_node(sim SOURCES src/ros/sim.cpp LIBS p2p_nav_in_process)
p2p_add_ros_node(planner_server SOURCES src/ros/planner_server.cpp)
p2p_add_ros_node(controller_server SOURCES src/ros/controller_server.cpp LIBS p2p_control)
p2p_add_ros_node(collision_monitor SOURCES src/ros/collision_monitor.cpp LIBS p2p_control)
p2p_add_ros_node(bt_navigator
  SOURCES src/ros/ros_services.cpp src/ros/bt_navigator.cpp
  LIBS p2p_nav p2p_monitor p2p_ros_trigger_policy nlohmann_json::nlohmann_json
       PkgConfig::TINYXML2)
p2p_add_ros_node(trigger SOURCES src/ros/trigger.cpp
  LIBS p2p_repair p2p_agents_bt p2p_ros_trigger_policy)
p2p_add_ros_node(offline_agents SOURCES src/ros/offline_agents.cpp LIBS p2p_offline)

p2p_add_gtest(test_ros_convert SOURCES test/ros/test_convert.cpp LIBS p2p_ros gtest_main)
p2p_add_gtest(test_ros_trigger_policy SOURCES test/ros/test_trigger_policy.cpp
              LIBS p2p_ros_trigger_policy gtest_main)

# rostests of the full stack. Their test executable is part of the default build, so that
# `rostest prompts_to_pavement <file>.test` works right after catkin_make.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # p2p_add_rostest_executable(<name> LIBS <libraries...>): test/ros/<name>.cpp, built by
  # default and by `tests`.
  function(p2p_add_rostest_executable name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(${name} test/ros/${name}.cpp)
    target_include_directories(${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(${name} ${ARG_LIBS} ${catkin_LIBRARIES} ${GTEST_LIBRARIES}
                          Threads::Threads)
    add_dependencies(${name} ${PROJECT_NAME}_generate_messages_cpp)
    add_dependencies(tests ${name})
  endfunction()
  p2p_add_rostest_executable(test_stack_outcome LIBS p2p_world p2p_library nlohmann_json::nlohmann_json)
  # Two offline backends side by side, each on a free port.
  p2p_add_rostest_executable(test_offline_endpoints
                             LIBS PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)
  add_rostest(test/ros/offline_endpoints.test DEPENDENCIES test_offline_endpoints offline_agents_node)
  # planner_server alone, fed scans and clears by the test.
  # A Groot2 client of ours against the navigator's monitor in the fire-truck stack.
  p2p_add_rostest_executable(test_groot_monitor LIBS p2p_monitor)
  add_rostest(test/ros/groot_monitor.test DEPENDENCIES test_groot_monitor bt_navigator_node)
  p2p_add_rostest_executable(test_planner_state LIBS p2p_world)
  add_rostest(test/ros/planner_state.test DEPENDENCIES test_planner_state planner_server_node)
  foreach(test fire_truck_blockage open_road replan_pull_over closed_endpoint untrusted_inputs
               three_goals server_respawn replan_flood oncoming_meets_at_truck sim_reset
               instruction_keeps_driving fire_truck_verified three_incidents
               fire_truck_from_library)
    add_rostest(test/ros/${test}.test DEPENDENCIES test_stack_outcome)
  endforeach()
endif()
