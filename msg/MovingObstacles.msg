# Published by bt_navigator with every scan (topic /moving_obstacles): the LiDAR tracks that
# move (nav::RoadPerception::movingObstacles), as they stand at the scan's stamp. The
# controller_server and the collision_monitor predict them to the time of each command.
Header header
MovingObstacle[] obstacles
