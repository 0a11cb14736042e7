# adjacent_edges_confusable: thesis fig 5.4 (STATES.md S1): the normals of
# l_a1 = ridge.e1 and l_a2 = ridge.e2 differ by less than the friction cone,
# so c1 and c2 share directions and neither position nor force tells the two
# contacts of v0 apart.
#
# ridge: triangle (-60,-6) (60,-6) (0,0), a flat ridge; e1 normal (1,10) at
#   84.29 deg, e2 normal (-1,10) at 95.71 deg: 11.42 deg apart.
# wedge: v0 = (0,-20) below P_r, as in the other two fixtures.
# Friction mu = 1/4: 2 atan mu = 28.07 deg > 11.42 deg before any widening;
#   with the +-2 deg window and the ~0.3 deg normal bound DGr(v0/e1) spans
#   67.97..100.61 deg and DGr(v0/e2) 79.39..112.03 deg: 21.2 deg in common, so
#   DG_i ∩ DG_j is unbounded (large forces along f_y are in both).
# Expected (S16, tests/s1_fixtures_test.cpp): config true, force true, joint
#   true. It stays so down to mu = 0.15 (2 atan mu = 17 deg).
format: 1
static:
  - name: ridge
    vertices: [[-60, -6], [60, -6], [0, 0]]
moving:
  name: wedge
  vertices: [[0, -20], [10, 2], [-10, -1]]
orientation_window: [-2, 2]
friction: 0.25
rho: 20
uncertainty:
  moving_shape: 0.05
  grasp_slip: 0.05
  grasp_slip_angle: 0.1
  robot_position: 0.05
  robot_orientation: 0.05
  static_shape: 0.05
  static_placement: 0.1
  force: [0.1, 0.1, 1]
  force_threshold: [1, 20]
