name: staggered_closure_truck_then_parked_car_oncoming
family: staggered_closure
description: "A truck stands in the ego lane at x = 55 m; a car is parked in the oncoming lane 30 m beyond the truck's front, at x = 92.25 m."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 135, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 55, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: car, x: 92.25, y: 1.75, yaw: 3.142, length: 4.5, width: 1.9, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [41.2, -1.75, 12]}
time_limit: 180
