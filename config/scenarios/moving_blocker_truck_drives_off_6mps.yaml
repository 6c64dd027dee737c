name: moving_blocker_truck_drives_off_6mps
family: moving_blocker
description: "A truck standing in our lane at 60 m drives off along it at 6 m/s at t = 46 s, while the car passes it: the car cannot finish the pass within what a pass of a standing truck needs, so it returns behind the truck and follows it to the goal."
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
     path: [[60.000, -1.750, 0.00], [60.000, -1.750, 46.00], [70.000, -1.750, 47.67], [80.000, -1.750, 49.33], [90.000, -1.750, 51.00], [100.000, -1.750, 52.67], [110.000, -1.750, 54.33], [120.000, -1.750, 56.00], [130.000, -1.750, 57.67], [140.000, -1.750, 59.33], [150.000, -1.750, 61.00], [160.000, -1.750, 62.67], [170.000, -1.750, 64.33], [180.000, -1.750, 66.00], [190.000, -1.750, 67.67], [200.000, -1.750, 69.33], [210.000, -1.750, 71.00], [220.000, -1.750, 72.67], [230.000, -1.750, 74.33], [240.000, -1.750, 76.00], [250.000, -1.750, 77.67], [260.000, -1.750, 79.33], [270.000, -1.750, 81.00], [280.000, -1.750, 82.67], [290.000, -1.750, 84.33]]}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 220
