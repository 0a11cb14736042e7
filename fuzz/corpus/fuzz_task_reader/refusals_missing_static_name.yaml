# expect: 5:5 static[0].name
# a static object without name
format: 1
static:
  - vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
