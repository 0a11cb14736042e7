# expect: 10:6 rho
# rho = 0
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
rho: 0
