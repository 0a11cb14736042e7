# expect: 9:13 moving.vertices
# a clockwise moving part
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [-5, 5], [5, 5], [5, -5]]
