name: negative_obstacle_length
road:
  centerline: [[0, 0], [100, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
ego: {x: 5, y: -1.75}
goal: {x: 90, y: -1.75}
obstacles:
  - {type: cone, x: 20, y: -1.75, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 30, y: -1.75, length: 0.4, width: 0.4, height: 0.7}
  - type: bus
    x: 50
    y: -1.75
    length: -12
    width: 2.5
    height: 3.2
expect: {baseline: failure, agentic: success}
time_limit: 60
