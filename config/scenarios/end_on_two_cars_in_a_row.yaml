name: end_on_two_cars_in_a_row
family: end_on_vehicles
description: "Two broken-down cars stand one behind the other in our lane at 30 m and 37 m, seen end-on; the oncoming lane is free."
road:
  centerline: [[0, 0], [250, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10.000, y: -1.750, yaw: 0.000, speed: 0}
goal: {x: 105.000, y: -1.750, yaw: 0.000}
obstacles:
  - {type: car, x: 40, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5}
  - {type: car, x: 47, y: -1.6, yaw: 0.05, length: 4.5, width: 1.8, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [28, -1.75, 14]}
time_limit: 90
