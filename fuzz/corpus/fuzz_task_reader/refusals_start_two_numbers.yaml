# expect: 10:24 start.configuration
# a configuration needs three entries
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
start: {configuration: [0, 50]}
