# two_static_objects: a floor and a separate beam floating above it; the gap
# under the beam is exactly the block's height, so the block can slide under
# the beam touching both objects at once (a zero-width slit of free space in
# the slice phi = 0, which a regularized Minkowski sum drops).
# The flush contact set {v0/floor.e2, v1/floor.e2} is realized in two
# disconnected places: left and right of the beam (under it, beam contacts
# are added; elsewhere phi must be 0 for flushness).
#
# floor: [0,10] x [-1,0], top edge e2 (10,0) -> (0,0).
# beam:  [4,6] x [1,2], bottom edge e0 (4,1) -> (6,1).
# block: [-1,1] x [0,1], gripper at the middle of the bottom edge.
# Expectations (derived by hand): two_static_objects.expect.yaml.
format: 1
static:
  - name: floor
    vertices: [[0, -1], [10, -1], [10, 0], [0, 0]]
  - name: beam
    vertices: [[4, 1], [6, 1], [6, 2], [4, 2]]
moving:
  name: block
  vertices: [[-1, 0], [1, 0], [1, 1], [-1, 1]]
rho: 1
