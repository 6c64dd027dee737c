name: traffic_side_backward_lane_truck
family: traffic_side
description: "Right-hand traffic driven toward -x: our lane is the map's backward lane (at y = +1.75, right of us), the oncoming lane is the map's forward one; a truck stands in our lane at x = 130 m."
road:
  centerline: [[0, 0], [220, 0]]
  lanes:
    - {id: eastbound, offset: -1.75, width: 3.5, direction: forward}
    - {id: westbound, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 205, y: 1.75, yaw: 3.14159, speed: 0}
goal: {x: 80, y: 1.75, yaw: 3.14159}
obstacles:
  - {type: truck, x: 130, y: 1.75, yaw: 3.14159, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [145, 1.75, 12]}
time_limit: 200
