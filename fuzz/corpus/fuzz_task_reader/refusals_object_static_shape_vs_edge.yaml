# expect: 7:33 static[0].uncertainty.static_shape
# the per-object override is too large
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
    uncertainty: {static_shape: 6}
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
