# expect: 7:5 static[1]
# the same polygon twice, written from another vertex
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
  - name: copy
    vertices: [[100, 10], [0, 10], [0, 0], [100, 0]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
