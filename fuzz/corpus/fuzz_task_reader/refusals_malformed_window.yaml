# expect: 10:27 orientation_window[1]
# t=x is not an orientation
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
orientation_window: [-30, t=x]
