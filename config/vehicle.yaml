# The car: kinematic bicycle model with the rear axle as reference point (metres, radians,
# seconds). Read by p2p::world::loadVehicleParams; unknown keys are errors.
wheelbase: 2.9
length: 4.7
width: 1.9
rear_overhang: 0.9        # rear axle to rear bumper; the front overhang is the rest (0.9 m)
height: 1.5
max_steering: 0.6         # |steering angle| limit
max_steering_rate: 1.0    # |steering rate| limit, rad/s
min_speed: -3.0           # reverse
max_speed: 12.0
max_accel: 3.0
max_decel: 3.0            # strongest braking, as a magnitude
