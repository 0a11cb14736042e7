# expect: 10:21 orientation_window
# 190 deg is -170 deg: the window would wrap across 180
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
orientation_window: [170, 190]
