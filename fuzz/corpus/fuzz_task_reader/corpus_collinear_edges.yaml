# collinear_edges: both polygons have a straight vertex (two consecutive
# collinear edges in the same direction).
#
# slab: [0,6] x [0,2] with its top split at the straight vertex a3 = (3,2):
#   e2 (6,2) -> (3,2) and e3 (3,2) -> (0,2) on one line.
# key: [-1,1] x [0,1] with its bottom split at the straight vertex b1 = (0,0),
#   the gripper origin: e0 (-1,0) -> (0,0) and e1 (0,0) -> (1,0).
# Expectations (derived by hand): collinear_edges.expect.yaml.
format: 1
static:
  - name: slab
    vertices: [[0, 0], [6, 0], [6, 2], [3, 2], [0, 2]]
moving:
  name: key
  vertices: [[-1, 0], [0, 0], [1, 0], [1, 1], [-1, 1]]
rho: 1
