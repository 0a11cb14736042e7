# expect: 10:7 goal
# a goal with both forms
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
goal: {configuration: [0, 50, 0], contacts: [v0/table.e2]}
