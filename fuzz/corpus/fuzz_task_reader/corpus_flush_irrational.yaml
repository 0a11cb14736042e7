# flush_irrational: a 2 x 2 square pushed into a right-angled corner whose
# walls run along (2,1) and (-1,2). The square's vertex b0 is the gripper
# origin; at (0, 0, phi) with cos phi = 2/sqrt5, sin phi = 1/sqrt5 its edges
# lie along the walls. That orientation is irrational:
# t = tan(phi/2) = sqrt5 - 2, the root of t^2 + 4t - 1 in (0, 1).
#
# vee: the block_corner L-shape mapped by (s,u) -> s(2,1) + u(-1,2):
#   e2 (8,4) -> (0,0) is the floor (along -(2,1), outward normal (-4,8)),
#   e3 (0,0) -> (-4,8) is the wall (outward normal (8,4)); a3 = (0,0) is the corner.
# Expectations (derived by hand): flush_irrational.expect.yaml.
format: 1
static:
  - name: vee
    vertices: [[-1, -3], [9, 2], [8, 4], [0, 0], [-4, 8], [-6, 7]]
moving:
  name: square
  vertices: [[0, 0], [2, 0], [2, 2], [0, 2]]
rho: 1
