# expect: 9:3 moving.name
# an empty name
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name:
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
