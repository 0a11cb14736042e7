# expect: 6:40 static[0].vertices[2][1]
# 1.0.0 is not a number
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 1.0.0], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
