name: bad_lane_direction
road:
  centerline: [[0, 0], [100, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backwards}
ego: {x: 5, y: -1.75}
goal: {x: 90, y: -1.75}
expect: {baseline: success, agentic: success}
time_limit: 60
