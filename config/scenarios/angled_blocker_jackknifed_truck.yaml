name: angled_blocker_jackknifed_truck
family: angled_blocker
description: "A truck at x = 55 m turned 0.4 rad across the road: from 0.6 m short of our shoulder's edge to 2.3 m into the oncoming lane, leaving 2.2 m of lane and shoulder on the left and 0.6 m on the right, too little for the car on either side."
road:
  centerline: [[0, 0], [180, 0]]
  lanes:
    - {id: ego, offset: -1.75, width: 3.5, direction: forward}
    - {id: oncoming, offset: 1.75, width: 3.5, direction: backward}
  shoulder: 1
  resolution: 0.2
ego: {x: 10, y: -1.75, yaw: 0, speed: 0}
goal: {x: 110, y: -1.75, yaw: 0}
obstacles:
  - {type: truck, x: 55, y: -0.8, yaw: 0.4, length: 10, width: 2.5, height: 3.5}
expect: {baseline: failure, agentic: operator, failure_near: [40, -1.75, 12]}
time_limit: 180
