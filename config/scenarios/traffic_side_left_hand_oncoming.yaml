name: traffic_side_left_hand_oncoming
family: traffic_side
description: "Left-hand traffic: a truck in our lane (left of the centre line) at x = 60 m; an oncoming car at 8 m/s in the lane right of the centre line passes the truck at t = 50 s, while the car waits behind it or passes."
road:
  centerline: [[0, 0], [480, 0]]
  lanes:
    - {id: ego, offset: 1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: -1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: 1.75, yaw: 0, speed: 0}
goal: {x: 120, y: 1.75, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: 1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: car, length: 4.5, width: 1.8, height: 1.5, path: [[460, -1.75, 0], [2, -1.75, 57.25]]}
expect: {baseline: failure, agentic: success, failure_near: [45, 1.75, 12]}
time_limit: 220
