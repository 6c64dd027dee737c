name: lane_width_3m_truck
family: lane_width
description: "3.0 m lanes: a 2.5 m wide truck parked in the middle of our lane at x = 40 m leaves 0.25 m on either side; the oncoming lane is free."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.5, width: 3.0, direction: forward}
    - {id: oncoming, offset: 1.5, width: 3.0, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.5, yaw: 0, speed: 0}
goal: {x: 100, y: -1.5, yaw: 0}
obstacles:
  - {type: truck, x: 40, y: -1.5, yaw: 0, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [25, -1.5, 12]}
time_limit: 150
