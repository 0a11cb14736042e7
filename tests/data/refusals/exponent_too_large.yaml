# expect: 6:25 static[0].vertices[1][0]
# a coordinate of 10^10000: refused before 10^10000 is computed
format: 1
static:
  - name: table
    vertices: [[0, 0], [1e10000, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
