# expect: 10:11 friction
# a friction coefficient with a denominator of 10^2000 (2001 digits)
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
friction: 1e-2000
