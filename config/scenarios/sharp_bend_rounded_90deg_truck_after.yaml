name: sharp_bend_rounded_90deg_truck_after
family: sharp_bend
description: "A sharp 90 degree left vertex that the road rounds, and a truck in the ego lane 45 m after the vertex."
road:
  centerline: [[0, 0], [70, 0], [70, 110]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 71.75, y: 95.0, yaw: 1.571}
obstacles:
  - {type: truck, x: 71.75, y: 45.0, yaw: 1.571, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: success, failure_near: [71.75, 30.2, 12]}
time_limit: 180
