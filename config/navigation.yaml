# How the car navigates, shared by both stacks (nav::loadNavigationSettings; every key is
# required, unknown keys are errors): the headless runner and the verifier's rollouts in
# process, and the ROS nodes bt_navigator, controller_server, planner_server and trigger,
# read this one file. Rates are per second of sim time.
tick_rate: 10.0         # behavior-tree ticks per second
goal_tolerance: 1.0     # m: a root SUCCESS this close to the goal has reached it
control_rate: 20.0      # controller cycles per second (MPPI and the drive primitives)
planner:
  time_budget_ms: 2000  # wall-clock safety net of one query; its iterations bound the search
  turning_radius: 6.0   # m: the smallest a path may use, above the car's own 4.2 m
