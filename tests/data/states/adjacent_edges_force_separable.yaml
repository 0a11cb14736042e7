# adjacent_edges_force_separable: thesis figs 5.1-5.2 (STATES.md S1): the
# vertex v0 of a wedge near the apex of a ridge, on l_a1 = ridge.e1 or
# l_a2 = ridge.e2. Position alone cannot tell the two contacts apart near the
# apex; the reaction force can: its direction is in c1 or in c2.
#
# ridge: triangle (-40,-40) (40,-40) (0,0); e1 = (40,-40) -> (0,0), outward
#   normal (1,1) at 45 deg; e2 = (0,0) -> (-40,-40), normal (-1,1) at 135 deg:
#   the normals are 90 deg apart.
# wedge: v0 = (0,-20), 20 mm below the gripper point P_r (the origin); the
#   other vertices (10,2), (-10,-1) keep clear of the ridge while v0 is near
#   the apex.
# Friction mu = 1/4: atan mu = 14.04 deg, 2 atan mu = 28.07 deg. Widening of
#   each cone c_k: the orientation window (+-2 deg, one realization piece; the
#   gripper-frame direction R(-phi) nu turns with phi) and the static edges'
#   normal bound (~0.3 deg): DGr(v0/e1) spans 28.66..61.34 deg in (f_x, f_y),
#   DGr(v0/e2) 118.66..151.34 deg; 57.3 deg apart. With the sensor box
#   eps_f = 0.1 N the widened cones meet only near zero: in (f_x, f_y) within
#   0.3 H_f (H_f = 1 N), in 3-D within 0.22 H_f and |tau| <= 0.05 H_tau.
# Expected (S16, tests/s1_fixtures_test.cpp): config true (the DCs overlap
#   near the apex), force false, joint false. It stays so up to mu = 0.7.
format: 1
static:
  - name: ridge
    vertices: [[-40, -40], [40, -40], [0, 0]]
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
