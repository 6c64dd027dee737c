name: invalid_yaml
road:
  centerline: [[0, 0], [100, 0]
  lanes: []
