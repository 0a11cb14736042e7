# expect: 6:15 static[0].vertices
# a bow tie: edges 0 and 2 cross
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 10], [100, 0], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
