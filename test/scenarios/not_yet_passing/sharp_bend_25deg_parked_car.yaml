name: sharp_bend_25deg_parked_car
family: sharp_bend
description: "A car parked in the ego lane in the middle of a sharp 25 degree right vertex that the road rounds."
road:
  centerline: [[0, 0], [60, 0], [150.631, -42.262]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 109.107, y: -24.83, yaw: -0.436}
obstacles:
  - {type: car, x: 59.188, y: -3.661, yaw: -0.218, length: 4.5, width: 1.9, height: 1.5}
expect: {baseline: failure, agentic: success, failure_near: [47.529, -1.958, 12]}
time_limit: 180
