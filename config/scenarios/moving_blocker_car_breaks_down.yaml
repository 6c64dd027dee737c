name: moving_blocker_car_breaks_down
family: moving_blocker
description: "A car 30 m ahead in our lane drives on at 5 m/s and breaks down at 90 m (t = 10 s): a blockage like any other, passed through the oncoming lane."
road:
  centerline: [[0, 0], [300, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1.0
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 150, y: -1.75, yaw: 0}
obstacles:
  - {type: car, length: 4.5, width: 1.8, height: 1.5,
     path: [[40.000, -1.750, 0.00], [50.000, -1.750, 2.00], [90.000, -1.750, 10.00]]}
expect: {baseline: failure, agentic: success, failure_near: [78, -1.75, 12]}
time_limit: 220
