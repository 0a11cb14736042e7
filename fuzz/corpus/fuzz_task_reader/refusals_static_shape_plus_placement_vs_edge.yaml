# expect: 12:21 uncertainty.static_placement
# each alone is shorter than half the 10 mm ends, but eps_a = 3 + 2.5 (3.24) is not
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  static_shape: 3
  static_placement: 2.5
