# expect: 11:17 uncertainty.static_shape
# 2*5 = 10 is not shorter than the 10 mm ends of the table
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  static_shape: 5.0
