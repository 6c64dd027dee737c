name: multi_incident_four_blockers
family: multi_incident
description: "Four incidents on a 500 m route: a truck at 60 m, a car at 160 m, a bus at 260 m and a barrier across our lane at 360 m."
road:
  centerline: [[0, 0], [500, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 440, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 60, y: -1.75, yaw: 0, length: 10, width: 2.5, height: 3.5}
  - {type: car, x: 160, y: -1.75, yaw: 0, length: 4.5, width: 1.8, height: 1.5}
  - {type: bus, x: 260, y: -1.75, yaw: 0, length: 12, width: 2.55, height: 3.2}
  - {type: barrier, x: 360, y: -1.75, yaw: 0, length: 0.5, width: 3.2, height: 1.0}
expect: {baseline: failure, agentic: success, failure_near: [45, -1.75, 12]}
time_limit: 600
