# pocket: a static box with a 4 x 4 cavity whose mouth (width 1) is narrower
# than the 2 x 2 block. At phi = 0 the block's positions inside the cavity
# form a hole of the C-obstacle slice (the case where Debian's CGAL 5.5.1 is
# known to lose holes of Minkowski sums; the slice test checks CGAL too).
#
# pocket: outer [0,6] x [0,6], cavity [1,5] x [1,5], mouth x in [5/2, 7/2].
#   a3 = (7/2,6), a4 = (7/2,5), a5 = (5,5), a6 = (5,1), a7 = (1,1), a8 = (1,5),
#   a9 = (5/2,5), a10 = (5/2,6); cavity floor e6 (5,1) -> (1,1), left wall
#   e7 (1,1) -> (1,5), ceiling e4 (7/2,5) -> (5,5) and e8 (1,5) -> (5/2,5).
# block: [-1,1] x [-1,1], gripper at its centre.
# Expectations (derived by hand): pocket.expect.yaml.
format: 1
static:
  - name: pocket
    vertices: [[0, 0], [6, 0], [6, 6], [3.5, 6], [3.5, 5], [5, 5], [5, 1], [1, 1], [1, 5],
               [2.5, 5], [2.5, 6], [0, 6]]
moving:
  name: block
  vertices: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
rho: 1
