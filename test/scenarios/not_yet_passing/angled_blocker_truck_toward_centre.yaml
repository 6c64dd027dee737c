name: angled_blocker_truck_toward_centre
family: angled_blocker
description: "A truck parked at x = 50 m turned 0.15 rad toward the centre line: its front corner reaches 0.5 m into the oncoming lane, which leaves 3.0 m of that lane free beside it."
road:
  centerline: [[0, 0], [190, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 110, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 50, y: -1.48, yaw: 0.15, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [35, -1.75, 12]}
time_limit: 150
