# expect: 8:25 static[0].uncertainty.static_placement
# a negative per-object tolerance
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
    uncertainty:
      static_placement: -1/10
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
