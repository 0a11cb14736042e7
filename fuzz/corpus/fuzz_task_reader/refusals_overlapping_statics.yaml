# expect: 7:5 static[1]
# the post reaches into the table
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
  - name: post
    vertices: [[50, 5], [60, 5], [60, 40], [50, 40]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
