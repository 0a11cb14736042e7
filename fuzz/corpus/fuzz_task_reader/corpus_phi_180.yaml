# phi_180: a 2 x 1 key held below itself (gripper off the part), turned by
# 180 deg (t = tan(phi/2) = inf): R = -I, the moved part is p - B.
#
# table: [-5,5] x [-2,0], top e2 (5,0) -> (-5,0), bottom e0 (-5,-2) -> (5,-2).
# key: [0,2] x [1,2]; at t = inf it occupies [px-2, px] x [py-2, py-1].
# Expectations (derived by hand): phi_180.expect.yaml.
format: 1
static:
  - name: table
    vertices: [[-5, -2], [5, -2], [5, 0], [-5, 0]]
moving:
  name: key
  vertices: [[0, 1], [2, 1], [2, 2], [0, 2]]
rho: 1
