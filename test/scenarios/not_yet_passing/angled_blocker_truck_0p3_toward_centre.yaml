name: angled_blocker_truck_0p3_toward_centre
family: angled_blocker
description: "An 8 m truck at x = 45 m turned 0.3 rad toward the centre line, its rear corner on the shoulder and its front corner 0.6 m into the oncoming lane; 2.9 m of that lane stay free."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 105, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 45, y: -1.78, yaw: 0.3, length: 8, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [30, -1.75, 12]}
time_limit: 150
