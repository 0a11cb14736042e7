# vertex_on_vertex: a unit square touching a 2 x 2 post corner to corner.
# A moving vertex exactly on a static vertex makes four basic contacts occur
# at once: the vertex on both closed static edges at that vertex and the
# static vertex on both closed moving edges at it. Alone they have order 2
# (the point is pinned, the part may still turn); with a flush face, order 3.
#
# post: [0,2] x [0,2], a2 = (2,2) top right, a0 = (0,0) bottom left.
# square: [0,1] x [0,1] with its vertex b0 at the gripper origin.
# Expectations (derived by hand): vertex_on_vertex.expect.yaml.
format: 1
static:
  - name: post
    vertices: [[0, 0], [2, 0], [2, 2], [0, 2]]
moving:
  name: square
  vertices: [[0, 0], [1, 0], [1, 1], [0, 1]]
rho: 1
