name: four_lane_both_blocked
family: four_lane
description: "Two lanes per direction; a fire truck and a truck block both lanes of ours at x = 60 m; the pass uses the inner oncoming lane."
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
goal: {x: 140, y: -1.75, yaw: 0}
obstacles:
  - {type: fire_truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: truck, x: 61, y: -5.25, yaw: 0, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 200
