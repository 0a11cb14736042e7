# expect: 6:15 static[0].vertices
# a clockwise static polygon
format: 1
static:
  - name: table
    vertices: [[0, 0], [0, 10], [100, 10], [100, 0]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
