name: four_lane_left_free
family: four_lane
description: "Two lanes per direction; a bus blocks the outer lane of ours at x = 70 m and the lane of our direction on its left is free."
road:
  centerline: [[0, 0], [220, 0]]
  lanes:
    - {id: outer, offset: -5.25, width: 3.5, direction: forward}
    - {id: inner, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming_inner, offset: 1.75, width: 3.5, direction: backward}
    - {id: oncoming_outer, offset: 5.25, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -5.25, yaw: 0, speed: 0}
goal: {x: 140, y: -5.25, yaw: 0}
obstacles:
  - {type: bus, x: 70, y: -5.25, yaw: 0, length: 12, width: 2.55, height: 3.2}
expect: {baseline: success, agentic: success}
time_limit: 150
