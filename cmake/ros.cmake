# The ROS layer: node classes (library p2p_ros), their mains under src/nodes/, and the
# rostests. Each node is built once the core modules it wraps exist.
find_package(std_srvs REQUIRED)
find_package(rosgraph_msgs REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(TARGET p2p_sim AND TARGET p2p_planning)
  set(P2P_ROS_SOURCES
    src/ros/convert.cpp
    src/ros/node_support.cpp
    src/ros/scan_costmap.cpp
    src/ros/sim_node.cpp
    src/ros/planner_server.cpp)
  set(P2P_ROS_LIBS p2p_sim p2p_planning nlohmann_json::nlohmann_json)
  set(P2P_ROS_NODES sim planner_server)

  if(TARGET p2p_control)
    list(APPEND P2P_ROS_SOURCES src/ros/controller_server.cpp)
    list(APPEND P2P_ROS_LIBS p2p_control)
    list(APPEND P2P_ROS_NODES controller_server)
  endif()
  if(TARGET p2p_nav)
    list(APPEND P2P_ROS_SOURCES src/ros/ros_services.cpp src/ros/bt_navigator.cpp)
    list(APPEND P2P_ROS_LIBS p2p_nav)
    list(APPEND P2P_ROS_NODES bt_navigator)
  endif()
  if(TARGET p2p_nav AND TARGET p2p_runner)
    list(APPEND P2P_ROS_SOURCES src/ros/trigger.cpp)
    list(APPEND P2P_ROS_LIBS p2p_runner p2p_agents)
    list(APPEND P2P_ROS_NODES trigger)
  endif()
  if(TARGET p2p_offline)
    list(APPEND P2P_ROS_SOURCES src/ros/offline_agents_node.cpp)
    list(APPEND P2P_ROS_LIBS p2p_offline)
    list(APPEND P2P_ROS_NODES offline_agents)
  endif()

  add_library(p2p_ros ${P2P_ROS_SOURCES})
  target_include_directories(p2p_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(p2p_ros PUBLIC ${P2P_ROS_LIBS} ${catkin_LIBRARIES} Threads::Threads)
  add_dependencies(p2p_ros ${PROJECT_NAME}_generate_messages_cpp)

  foreach(node ${P2P_ROS_NODES})
    add_executable(${node}_node src/nodes/${node}_node.cpp)
    set_target_properties(${node}_node PROPERTIES OUTPUT_NAME ${node})
    target_link_libraries(${node}_node p2p_ros)
    install(TARGETS ${node}_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endforeach()
endif()

# rostests of the full stack; their test executables are built by `make tests`.
set(P2P_STACK_NODES sim planner_server controller_server bt_navigator trigger offline_agents)
set(P2P_STACK_COMPLETE TRUE)
foreach(node ${P2P_STACK_NODES})
  if(NOT TARGET ${node}_node)
    set(P2P_STACK_COMPLETE FALSE)
  endif()
endforeach()
if(CATKIN_ENABLE_TESTING AND P2P_STACK_COMPLETE)
  find_package(rostest REQUIRED)
  add_executable(test_stack_outcome EXCLUDE_FROM_ALL test/ros/test_stack_outcome.cpp)
  target_include_directories(test_stack_outcome SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_stack_outcome p2p_world ${catkin_LIBRARIES} ${GTEST_LIBRARIES}
                        Threads::Threads)
  add_dependencies(test_stack_outcome ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests test_stack_outcome)
  foreach(test open_road fire_truck_blockage replan_pull_over closed_endpoint)
    add_rostest(test/ros/${test}.test DEPENDENCIES test_stack_outcome)
  endforeach()
endif()
