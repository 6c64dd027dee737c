name: staggered_closure_cones_then_barrier_24m
family: staggered_closure
description: "Eight cones close the ego lane from x = 50 to 70 m; a barrier stands across the oncoming lane 24 m further on, at x = 94 m."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 135, y: -1.75, yaw: 0}
obstacles:
  - {type: cone, x: 50.0, y: -3.5, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 52.857, y: -2.769, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 55.714, y: -2.037, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 58.571, y: -1.306, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 61.429, y: -0.574, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 64.286, y: -0.3, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 67.143, y: -0.3, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 70.0, y: -0.3, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: barrier, x: 94, y: 1.75, yaw: 0, length: 0.5, width: 3.4, height: 1}
expect: {baseline: failure, agentic: success, failure_near: [40, -1.75, 12]}
time_limit: 180
