name: path_time_not_increasing
road:
  centerline: [[0, 0], [100, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
ego: {x: 5, y: -1.75}
goal: {x: 90, y: -1.75}
obstacles:
  - type: pedestrian
    length: 0.5
    width: 0.5
    height: 1.75
    path:
      - [40, -4, 0]
      - [40, -1, 3]
      - [40, 2, 3]
expect: {baseline: failure, agentic: success}
time_limit: 60
