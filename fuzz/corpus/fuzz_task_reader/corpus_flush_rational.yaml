# flush_rational: a 2 x 1 block flush on a ramp whose top face runs along the
# direction (4, 3), so the flush orientation is rational but not zero:
# t = tan(phi/2) = 1/3, i.e. cos phi = 4/5, sin phi = 3/5, and the block's
# bottom edge R(1, 0) = (4/5, 3/5) is parallel to the ramp face.
#
# ramp: right triangle (0,0) (12,0) (12,9); its edge e2 runs (12,9) -> (0,0)
#   along -(4,3), length 15, outward normal nu = (-9, 12).
# block: gripper at the middle of the bottom edge e0 (-1,0) -> (1,0).
# Expectations (derived by hand): flush_rational.expect.yaml.
format: 1
static:
  - name: ramp
    vertices: [[0, 0], [12, 0], [12, 9]]
moving:
  name: block
  vertices: [[-1, 0], [1, 0], [1, 2], [-1, 2]]
rho: 1
