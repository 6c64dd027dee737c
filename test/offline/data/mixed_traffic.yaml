name: mixed_traffic
description: Test scene for the offline vision - a bus blocks the ego lane, oncoming car and truck, a pedestrian on the shoulder.
road:
  centerline: [[0, 0], [200, 0]]      # polyline, metres; lanes are offsets from it
  lanes:                              # offset > 0 is left of the centerline
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1.0                       # drivable only under allow_shoulder
  resolution: 0.2                     # occupancy grid cell size
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 120, y: -1.75, yaw: 0}
obstacles:
  - {type: bus, x: 60, y: -1.75, yaw: 0, length: 12, width: 2.5, height: 3.2}
  - {type: car, x: 45, y: 1.75, yaw: 3.14159, length: 4.5, width: 1.8, height: 1.5}
  - {type: pedestrian, x: 30, y: -4.0, yaw: 0, length: 0.5, width: 0.5, height: 1.8}
  - {type: cone, x: 25, y: -3.2, yaw: 0, length: 0.4, width: 0.4, height: 0.7}
  - {type: truck, x: 90, y: 1.75, yaw: 3.14159, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success}
time_limit: 180
