# adjacent_edges_torque_only: thesis fig 5.3 (STATES.md S1): only the torque
# tells the two contacts of v0 on l_a1 = ridge.e1 and l_a2 = ridge.e2 apart: a
# positive torque about P_r means l_a1, a negative one l_a2.
#
# ridge: triangle (-60,-20) (60,-20) (0,0); e1 normal (1,3) at 71.57 deg, e2
#   normal (-1,3) at 108.43 deg: 36.87 deg apart.
# wedge: v0 = (0,-20) right below P_r, so tau = 20 f_x and, with rho = 20 mm,
#   tau / rho = f_x: the lines of action of c1 pass right of P_r (tau > 0),
#   those of c2 left of it (tau < 0).
# Friction mu = 1/10: atan mu = 5.71 deg. Widened (+-2 deg window, ~0.3 deg
#   normal bound) DGr(v0/e1) spans 63.58..79.55 deg, DGr(v0/e2)
#   100.45..116.42 deg: 20.9 deg apart, each within 10.45 deg of the f_y axis.
# Without the torque: the force sensor's eps_fx = eps_fy = 0.3 N let the
#   (f_x, f_y) projections of the two DGs share forces up to f_y ~ eps_fx /
#   tan 10.45 deg + eps_fy = 1.93 N > H_f = 1 N: significant.
# With it: eps_tau = 0.4 N mm, eps_tau / rho = 0.02 N, measures f_x 15 times
#   more finely; the 3-D DGs meet only within 0.51 H_f of the axis and
#   |tau| <= 0.04 H_tau, inside the threshold cylinder.
# Expected (S16, tests/s1_fixtures_test.cpp): config true, force false, joint
#   false. Force stays false up to eps_tau = 1.6 N mm and turns true at 3.2.
format: 1
static:
  - name: ridge
    vertices: [[-60, -20], [60, -20], [0, 0]]
moving:
  name: wedge
  vertices: [[0, -20], [10, 2], [-10, -1]]
orientation_window: [-2, 2]
friction: 0.1
rho: 20
uncertainty:
  moving_shape: 0.05
  grasp_slip: 0.05
  grasp_slip_angle: 0.1
  robot_position: 0.05
  robot_orientation: 0.05
  static_shape: 0.05
  static_placement: 0.1
  force: [0.3, 0.3, 0.4]
  force_threshold: [1, 10]
