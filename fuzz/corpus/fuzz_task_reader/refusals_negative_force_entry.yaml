# expect: 11:21 uncertainty.force[2]
# a negative torque tolerance
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  force: [0.1, 0.1, -5]
