name: multi_incident_truck_then_parked_car_oncoming
family: multi_incident
description: "A truck at 60 m, then a car parked in our lane at 210 m; an oncoming car at 10 m/s sets off at t = 60 s and reaches the parked car about when the car does."
road:
  centerline: [[0, 0], [400, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 320, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: car, x: 210, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5}
  - {type: car, length: 4.5, width: 1.8, height: 1.5,
     path: [[398, 1.75, 0], [398, 1.75, 60], [388, 1.75, 61.0], [378, 1.75, 62.0], [368, 1.75, 63.0], [358, 1.75, 64.0], [348, 1.75, 65.0], [338, 1.75, 66.0], [328, 1.75, 67.0], [318, 1.75, 68.0], [308, 1.75, 69.0], [298, 1.75, 70.0], [288, 1.75, 71.0], [278, 1.75, 72.0], [268, 1.75, 73.0], [258, 1.75, 74.0], [248, 1.75, 75.0], [238, 1.75, 76.0], [228, 1.75, 77.0], [218, 1.75, 78.0], [208, 1.75, 79.0], [198, 1.75, 80.0], [188, 1.75, 81.0], [178, 1.75, 82.0], [168, 1.75, 83.0], [158, 1.75, 84.0], [148, 1.75, 85.0], [138, 1.75, 86.0], [128, 1.75, 87.0], [118, 1.75, 88.0], [108, 1.75, 89.0], [98, 1.75, 90.0], [88, 1.75, 91.0], [78, 1.75, 92.0], [68, 1.75, 93.0], [58, 1.75, 94.0], [48, 1.75, 95.0], [38, 1.75, 96.0], [28, 1.75, 97.0], [18, 1.75, 98.0], [8, 1.75, 99.0], [-2, 1.75, 100.0]]}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 400
