# expect: 11:18 uncertainty.moving_feeder
# 2 eps_pp >= d_M = |(-1,-1) - (1,1)| = 2.83 mm: 3.15 has no bound
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
uncertainty:
  moving_feeder: 1.5
