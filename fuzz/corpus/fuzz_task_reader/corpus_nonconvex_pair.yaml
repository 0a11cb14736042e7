# nonconvex_pair: a non-convex L-shaped part in the slot of a non-convex comb.
# The slot is exactly as wide as the L's foot, so at phi = 0 the L slides in
# it only vertically: a zero-width slit of the C-obstacle slice, between two
# non-convex polygons (both are cut into convex pieces by the library).
#
# comb: base [0,7] x [0,1], teeth [0,1], [3,4], [6,7] up to y = 3;
#   a8 = (3,1), a9 = (1,1), a10 = (1,3); e7 (3,3) -> (3,1), e8 (3,1) -> (1,1),
#   e9 (1,1) -> (1,3), e10 (1,3) -> (0,3).
# L: foot [0,2] x [0,1], leg [0,1] x [1,2]; gripper at its corner b0.
# Expectations (derived by hand): nonconvex_pair.expect.yaml.
format: 1
static:
  - name: comb
    vertices: [[0, 0], [7, 0], [7, 3], [6, 3], [6, 1], [4, 1], [4, 3], [3, 3], [3, 1], [1, 1],
               [1, 3], [0, 3]]
moving:
  name: L
  vertices: [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
rho: 1
