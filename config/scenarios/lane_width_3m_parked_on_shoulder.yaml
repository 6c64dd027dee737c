name: lane_width_3m_parked_on_shoulder
family: lane_width
description: "3.0 m lanes and a 2.3 m shoulder: a car parked wholly on the shoulder at x = 50 m, 0.2 m from our lane's edge; the lane is free."
road:
  centerline: [[0, 0], [160, 0]]
  lanes:
    - {id: ego, offset: -1.5, width: 3.0, direction: forward}
    - {id: oncoming, offset: 1.5, width: 3.0, direction: backward}
  shoulder: 2.3
  resolution: 0.2
ego: {x: 10, y: -1.5, yaw: 0, speed: 0}
goal: {x: 100, y: -1.5, yaw: 0}
obstacles:
  - {type: car, x: 50, y: -4.1, yaw: 0, length: 4.5, width: 1.8, height: 1.5}
expect: {baseline: success, agentic: success}
time_limit: 90
