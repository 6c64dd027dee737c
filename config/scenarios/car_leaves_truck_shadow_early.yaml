name: car_leaves_truck_shadow_early
family: static_blocker
description: "A car parked in the ego lane at x = 77 m, hidden in the LiDAR shadow of a truck at x = 60 m, drives off at 8 m/s at t = 12 s, before the car reaches the truck."
road:
  centerline: [[0, 0], [200, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 120, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: car, length: 4.5, width: 1.8, height: 1.5,
     path: [[77, -1.75, 0], [77, -1.75, 12], [198, -1.75, 27.125]]}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 180
