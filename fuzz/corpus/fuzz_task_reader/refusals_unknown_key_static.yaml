# expect: 7:5 static[0].colour
# unknown key in a static object
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
    colour: red
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
