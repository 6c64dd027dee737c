name: end_on_car_and_van_oncoming_gone
family: end_on_vehicles
description: "A crashed car at 40 m and a van 6 m beyond it stand end-on in our lane; an oncoming car has gone by before the car arrives."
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
  - {type: car, x: 50, y: -1.8, yaw: -0.1, length: 4.5, width: 1.8, height: 1.5}
  - {type: car, x: 57, y: -1.9, yaw: 0, length: 5.5, width: 2.1, height: 2.2}
  - {type: car, length: 4.5, width: 1.8, height: 1.5,
     path: [[130.000, 1.750, 0.00], [120.000, 1.750, 1.25], [110.000, 1.750, 2.50], [100.000, 1.750, 3.75], [90.000, 1.750, 5.00], [80.000, 1.750, 6.25], [70.000, 1.750, 7.50], [60.000, 1.750, 8.75], [50.000, 1.750, 10.00], [40.000, 1.750, 11.25], [30.000, 1.750, 12.50], [20.000, 1.750, 13.75], [10.000, 1.750, 15.00]]}
expect: {baseline: failure, agentic: success, failure_near: [38, -1.75, 14]}
time_limit: 90
