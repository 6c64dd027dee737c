name: angled_blocker_car_nose_to_shoulder
family: angled_blocker
description: "A car stopped across our lane at x = 40 m, turned 0.4 rad with its nose toward the shoulder and its rear at the centre line; the oncoming lane is free."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 95, y: -1.75, yaw: 0}
obstacles:
  - {type: car, x: 40, y: -1.75, yaw: -0.4, length: 4.5, width: 1.8, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [28, -1.75, 12]}
time_limit: 150
