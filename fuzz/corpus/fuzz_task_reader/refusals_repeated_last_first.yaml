# expect: 9:50 moving.vertices[4]
# the polygon is closed by repeating the first vertex
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5], [-5, -5]]
