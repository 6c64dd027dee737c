# ROS messages, services and actions of the package, and the catkin_package() call.
set(P2P_CATKIN_COMPONENTS
  roscpp std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs
  actionlib actionlib_msgs move_base_msgs tf2 tf2_ros message_generation)
find_package(catkin REQUIRED COMPONENTS ${P2P_CATKIN_COMPONENTS})

add_message_files(DIRECTORY msg FILES BtFailure.msg CollisionMonitorIntervention.msg
                  MovingObstacle.msg MovingObstacles.msg)
add_service_files(DIRECTORY srv FILES LoadSubtree.srv SpawnObstacle.srv StepReport.srv)
add_action_files(DIRECTORY action FILES ComputePathToPose.action FollowPath.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs nav_msgs sensor_msgs
                 visualization_msgs actionlib actionlib_msgs move_base_msgs tf2 tf2_ros)
