# expect: 7:38 static[0].uncertainty.moving_shape
# a per-object uncertainty map may hold static_* entries only
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
    uncertainty: {static_shape: 0.1, moving_shape: 0.1}
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
