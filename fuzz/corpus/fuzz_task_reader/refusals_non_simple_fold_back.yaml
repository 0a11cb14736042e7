# expect: 6:15 static[0].vertices
# edge 1 folds back onto edge 0
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [50, 0], [50, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
