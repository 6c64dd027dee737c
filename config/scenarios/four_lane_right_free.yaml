name: four_lane_right_free
family: four_lane
description: "Two lanes per direction; the car drives in the inner lane of ours, a truck blocks it at x = 60 m and the lane of our direction on its right is free."
road:
  centerline: [[0, 0], [220, 0]]
  lanes:
    - {id: outer, offset: -5.25, width: 3.5, direction: forward}
    - {id: inner, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming_inner, offset: 1.75, width: 3.5, direction: backward}
    - {id: oncoming_outer, offset: 5.25, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 130, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
expect: {baseline: success, agentic: success}
time_limit: 150
