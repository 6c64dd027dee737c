name: lane_width_3_75m_bus
family: lane_width
description: "3.75 m lanes: a bus parked in the middle of our lane at x = 45 m; the oncoming lane is free."
road:
  centerline: [[0, 0], [190, 0]]
  lanes:
    - {id: ego, offset: -1.875, width: 3.75, direction: forward}
    - {id: oncoming, offset: 1.875, width: 3.75, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.875, yaw: 0, speed: 0}
goal: {x: 110, y: -1.875, yaw: 0}
obstacles:
  - {type: bus, x: 45, y: -1.875, yaw: 0, length: 12, width: 2.55, height: 3.2}
expect: {baseline: failure, agentic: success, failure_near: [29, -1.875, 12]}
time_limit: 150
