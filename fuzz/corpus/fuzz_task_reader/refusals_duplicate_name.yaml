# expect: 7:11 static[1].name
# two static objects called table
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
  - name: table
    vertices: [[0, 20], [10, 20], [10, 30], [0, 30]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
