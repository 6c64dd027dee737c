name: unknown_obstacle_type
road:
  centerline: [[0, 0], [100, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
ego: {x: 5, y: -1.75}
goal: {x: 90, y: -1.75}
obstacles:
  - {type: firetruck, x: 50, y: -1.75, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success}
time_limit: 60
