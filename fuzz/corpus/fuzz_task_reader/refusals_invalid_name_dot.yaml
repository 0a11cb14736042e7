# expect: 5:11 static[0].name
# a dot in a name
format: 1
static:
  - name: table.top
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
