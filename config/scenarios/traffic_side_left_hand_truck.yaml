name: traffic_side_left_hand_truck
family: traffic_side
description: "Left-hand traffic: our lane (forward) lies left of the centre line and the oncoming lane right of it; a truck is parked in our lane at x = 70 m."
road:
  centerline: [[0, 0], [220, 0]]
  lanes:
    - {id: ego, offset: 1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: -1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: 1.75, yaw: 0, speed: 0}
goal: {x: 140, y: 1.75, yaw: 0}
obstacles:
  - {type: truck, x: 70, y: 1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [55, 1.75, 12]}
time_limit: 200
