# expect: 11:15 uncertainty.grasp_slip
# a percentage is not a number
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  grasp_slip: 5%
