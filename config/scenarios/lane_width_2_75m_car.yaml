name: lane_width_2_75m_car
family: lane_width
description: "2.75 m lanes with 0.75 m shoulders: a car stopped in our lane at x = 40 m; the oncoming lane is free."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.375, width: 2.75, direction: forward}
    - {id: oncoming, offset: 1.375, width: 2.75, direction: backward}
  shoulder: 0.75
  resolution: 0.2
ego: {x: 10, y: -1.375, yaw: 0, speed: 0}
goal: {x: 95, y: -1.375, yaw: 0}
obstacles:
  - {type: car, x: 40, y: -1.375, yaw: 0, length: 4.5, width: 1.8, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [28, -1.375, 12]}
time_limit: 150
