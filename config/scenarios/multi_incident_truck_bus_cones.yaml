name: multi_incident_truck_bus_cones
family: multi_incident
description: "One route, three incidents: a truck at 60 m, a bus at 180 m, and a cone taper closing our lane at 300-320 m."
road:
  centerline: [[0.000, 0.000], [480.000, 0.000]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10.000, y: -1.750, yaw: 0.0000, speed: 0}
goal: {x: 400.000, y: -1.750, yaw: 0.0000}
obstacles:
  - {type: truck, x: 60.000, y: -1.750, yaw: 0.000, length: 10, width: 2.5, height: 3.5}
  - {type: bus, x: 180.000, y: -1.750, yaw: 0.000, length: 12, width: 2.55, height: 3.2}
  - {type: cone, x: 300.000, y: -3.500, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 302.857, y: -2.586, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 305.714, y: -1.671, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 308.571, y: -0.757, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 311.429, y: -0.300, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 314.286, y: -0.300, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 317.143, y: -0.300, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
  - {type: cone, x: 320.000, y: -0.300, yaw: 0.000, length: 0.4, width: 0.4, height: 0.7}
expect: {baseline: failure, agentic: success, failure_near: [45.000, -1.750, 12]}
time_limit: 450
