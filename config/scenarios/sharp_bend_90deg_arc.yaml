name: sharp_bend_90deg_arc
family: sharp_bend
description: "A 90 degree right bend drawn as an arc of radius 20 m; nothing on the road."
road:
  centerline: [[0, 0], [40, 0], [41.96, -0.096], [43.902, -0.384], [45.806, -0.861], [47.654, -1.522], [49.428, -2.362], [51.111, -3.371], [52.688, -4.54], [54.142, -5.858], [55.46, -7.312], [56.629, -8.889], [57.638, -10.572], [58.478, -12.346], [59.139, -14.194], [59.616, -16.098], [59.904, -18.04], [60.0, -20.0], [60.0, -100.0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 58.25, y: -70.0, yaw: -1.571}
obstacles: []
expect: {baseline: success, agentic: success}
time_limit: 120
