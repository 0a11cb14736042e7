# u_shaped_part: a non-convex U-shaped moving part (opening downwards) around
# a static peg exactly as wide as the U's notch. Contacts occur inside the U:
# on the notch walls, its ceiling and its inner corners.
#
# peg: [-1,1] x [-3,1], top edge e2 (1,1) -> (-1,1), a2 = (1,1), a3 = (-1,1).
# U: outer [-3,3] x [0,4], notch [-1,1] x [0,2] (gripper at the notch's
#   mouth): b1 = (-1,0) -> b2 = (-1,2) (left inner wall e1), b2 -> b3 = (1,2)
#   (ceiling e2), b3 -> b4 = (1,0) (right inner wall e3).
# Expectations (derived by hand): u_shaped_part.expect.yaml.
format: 1
static:
  - name: peg
    vertices: [[-1, -3], [1, -3], [1, 1], [-1, 1]]
moving:
  name: U
  vertices: [[-3, 0], [-1, 0], [-1, 2], [1, 2], [1, 0], [3, 0], [3, 4], [-3, 4]]
rho: 1
