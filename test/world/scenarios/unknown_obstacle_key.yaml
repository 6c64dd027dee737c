name: unknown_obstacle_key
road:
  centerline: [[0, 0], [100, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
ego: {x: 5, y: -1.75}
goal: {x: 90, y: -1.75}
obstacles:
  - {type: car, x: 50, y: -1.75, length: 4.5, width: 1.8, height: 1.5, colour: red}
expect: {baseline: failure, agentic: success}
time_limit: 60
