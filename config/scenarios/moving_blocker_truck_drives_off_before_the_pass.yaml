name: moving_blocker_truck_drives_off_before_the_pass
family: moving_blocker
description: "A truck standing in our lane at 60 m drives off along it at 6 m/s at t = 38 s, while the car waits behind it to pass: the car does not pull out and follows the truck to the goal."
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
  - {type: truck, length: 10, width: 2.5, height: 3.5,
     path: [[60.000, -1.750, 0.00], [60.000, -1.750, 38.00], [70.000, -1.750, 39.67], [80.000, -1.750, 41.33], [90.000, -1.750, 43.00], [100.000, -1.750, 44.67], [110.000, -1.750, 46.33], [120.000, -1.750, 48.00], [130.000, -1.750, 49.67], [140.000, -1.750, 51.33], [150.000, -1.750, 53.00], [160.000, -1.750, 54.67], [170.000, -1.750, 56.33], [180.000, -1.750, 58.00], [190.000, -1.750, 59.67], [200.000, -1.750, 61.33], [210.000, -1.750, 63.00], [220.000, -1.750, 64.67], [230.000, -1.750, 66.33], [240.000, -1.750, 68.00], [250.000, -1.750, 69.67], [260.000, -1.750, 71.33], [270.000, -1.750, 73.00], [280.000, -1.750, 74.67], [290.000, -1.750, 76.33]]}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 220
