name: sharp_bend_rounded_60deg
family: sharp_bend
description: "A sharp 60 degree left vertex that the road rounds; nothing on the road."
road:
  centerline: [[0, 0], [70, 0], [120.0, 86.603]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 99.016, y: 46.756, yaw: 1.047}
obstacles: []
expect: {baseline: success, agentic: success}
time_limit: 120
