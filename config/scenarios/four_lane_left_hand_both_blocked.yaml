name: four_lane_left_hand_both_blocked
family: four_lane
description: "Left-hand traffic, two lanes per direction: ours lie left of the centre line; a truck and a bus block both at x = 60 m; the pass uses the oncoming lane next to the centre line, on our right."
road:
  centerline: [[0, 0], [220, 0]]
  lanes:
    - {id: outer, offset: 5.25, width: 3.5, direction: forward}
    - {id: inner, offset: 1.75, width: 3.5, direction: forward}
    - {id: oncoming_inner, offset: -1.75, width: 3.5, direction: backward}
    - {id: oncoming_outer, offset: -5.25, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: 5.25, yaw: 0, speed: 0}
goal: {x: 140, y: 5.25, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: 5.25, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: bus, x: 62, y: 1.75, yaw: 0, length: 12, width: 2.55, height: 3.2}
expect: {baseline: failure, agentic: success, failure_near: [45, 5.25, 12]}
time_limit: 200
