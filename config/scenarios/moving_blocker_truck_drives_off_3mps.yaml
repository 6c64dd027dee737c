name: moving_blocker_truck_drives_off_3mps
family: moving_blocker
description: "A truck standing in our lane at 60 m drives off along it at 3 m/s at t = 48 s, when the car is nearly past it: the car completes the pass and returns to its lane ahead of the truck."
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
     path: [[60.000, -1.750, 0.00], [60.000, -1.750, 48.00], [70.000, -1.750, 51.33], [80.000, -1.750, 54.67], [90.000, -1.750, 58.00], [100.000, -1.750, 61.33], [110.000, -1.750, 64.67], [120.000, -1.750, 68.00], [130.000, -1.750, 71.33], [140.000, -1.750, 74.67], [150.000, -1.750, 78.00], [160.000, -1.750, 81.33], [170.000, -1.750, 84.67], [180.000, -1.750, 88.00], [190.000, -1.750, 91.33], [200.000, -1.750, 94.67], [210.000, -1.750, 98.00], [220.000, -1.750, 101.33], [230.000, -1.750, 104.67], [240.000, -1.750, 108.00], [250.000, -1.750, 111.33], [260.000, -1.750, 114.67], [270.000, -1.750, 118.00], [280.000, -1.750, 121.33], [290.000, -1.750, 124.67]]}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 220
