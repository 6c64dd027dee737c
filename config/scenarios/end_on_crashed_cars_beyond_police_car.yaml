name: end_on_crashed_cars_beyond_police_car
family: end_on_vehicles
description: "A police car stands in our lane at 35 m; beyond it two crashed cars stand end-on, at 43 m askew in the lane and at 50 m half on the shoulder; the oncoming lane is free."
road:
  centerline: [[0, 0], [250, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10.000, y: -1.750, yaw: 0.000, speed: 0}
goal: {x: 120.000, y: -1.750, yaw: 0.000}
obstacles:
  - {type: car, x: 45, y: -1.75, yaw: 0, length: 4.8, width: 1.9, height: 1.6}
  - {type: car, x: 53, y: -2, yaw: 0.25, length: 4.5, width: 1.8, height: 1.5}
  - {type: car, x: 60, y: -3.3, yaw: -0.15, length: 4.5, width: 1.8, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [33, -1.75, 14]}
time_limit: 90
