name: staggered_closure_barrier_then_cones_oncoming
family: staggered_closure
description: "A barrier stands across the ego lane at x = 50 m; five cones stand along the oncoming lane's centre from x = 80 to 92 m."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 130, y: -1.75, yaw: 0}
obstacles:
  - {type: barrier, x: 50, y: -1.75, yaw: 0, length: 0.5, width: 3.4, height: 1}
  - {type: cone, x: 80, y: 1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 83, y: 1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 86, y: 1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 89, y: 1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 92, y: 1.75, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
expect: {baseline: failure, agentic: success, failure_near: [40, -1.75, 12]}
time_limit: 180
