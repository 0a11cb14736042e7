# expect: 11:23 uncertainty.static_measurement
# the measurement tolerance is too large
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  static_measurement: 7
