# expect: 10:32 start.configuration[2]
# a unit suffix
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
start: {configuration: [0, 50, 3 deg]}
