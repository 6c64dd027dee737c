# A tracked road user the controller and the collision monitor avoid: an oriented box moving
# at constant speed and turn rate, in the frame of the MovingObstacles header, at its stamp.
# The obstacle tracker's id (unique within one run of bt_navigator).
int32 track_id
# Centre of the box, m.
float64 x
float64 y
# Velocity, m/s.
float64 vx
float64 vy
# Box extent along and across yaw, m.
float64 length
float64 width
float64 yaw
# Turn rate of the velocity and the box (a road user following a bend), rad/s.
float64 yaw_rate
