# expect: 6:34 static[0].vertices[2]
# a vertex with three coordinates
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10, 0], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
