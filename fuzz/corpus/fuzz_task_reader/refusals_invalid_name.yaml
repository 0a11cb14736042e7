# expect: 5:11 static[0].name
# a space in a name
format: 1
static:
  - name: my table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
