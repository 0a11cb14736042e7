# expect: 5:11 static[0].name
# a static object and the part share a name
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: table
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
