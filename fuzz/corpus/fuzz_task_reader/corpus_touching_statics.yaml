# touching_statics: two static squares sharing the edge x = 2 (they touch,
# they do not overlap): left.a2 and right.a3 are the same point (2,2), and
# left.a1, right.a0 are both (2,0). A moving vertex there is on two static
# vertices at once: eight basic contacts from one point, plus the edge ones.
#
# left: [0,2] x [0,2]; right: [2,4] x [0,2]; block: [-1,1] x [0,1], gripper
# at the middle of its bottom edge.
# Expectations (derived by hand): touching_statics.expect.yaml.
format: 1
static:
  - name: left
    vertices: [[0, 0], [2, 0], [2, 2], [0, 2]]
  - name: right
    vertices: [[2, 0], [4, 0], [4, 2], [2, 2]]
moving:
  name: block
  vertices: [[-1, 0], [1, 0], [1, 1], [-1, 1]]
rho: 1
