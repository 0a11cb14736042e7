# expect: 6:15 static[0].vertices
# vertex 4 touches edge 0
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [50, 10], [50, 0], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
