# LiDAR perception of both stacks (nav::loadPerceptionSettings; unknown keys are errors):
# the costmaps' obstacle layer and the obstacle tracker. Metres, seconds.
curb_margin: 0.3        # returns this close to the road edge are the curb, not an object
                        # (plus 3 heading_std of sensing_noise per metre of range)
corridor_margin: 0.3    # added to the car's half-width for IsObstacleAhead and straight drives
obstacle_decay: 3.0     # costmap obstacle cells no beam has hit for this long are forgotten
                        # (cells in a LiDAR shadow are never cleared by a beam)
moving_speed: 1.5       # tracks at least this fast go to the controller and the collision
                        # monitor as moving boxes; slower ones are left to the scan returns
moving_hits: 8          # ... once returns held them in this many scans, the latest included
tracker:
  cluster_gap: 1.0      # returns closer than this are one object
  hits_to_confirm: 3    # scans in a row before a track is reported
  misses_to_delete: 5   # scans in a row without returns before a track is dropped
  gate: 3.0             # farthest a track's predicted centre may lie from a cluster's
sensing_noise:          # what the stack is given of the simulated world; the simulator keeps
                        # the truth for contacts and the record. enabled: true, or
                        # p2p_run_scenario and p2p_eval --sensing-noise, turn it on
                        # (docs/perception_and_control.md: what the suite does with it).
  enabled: false
  range_std: 0.025      # Gaussian LiDAR range noise, metres
  dropout: 0.01         # chance that a return is lost
  position_std: 0.05    # localisation error along and across the car, metres
  heading_std: 0.5      # localisation heading error, degrees
  correlation_time: 2.0 # seconds: the pose error drifts as a localiser's does
