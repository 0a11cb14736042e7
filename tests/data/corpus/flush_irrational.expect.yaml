# Probes of flush_irrational.yaml, derived by hand. An orientation given as
# {poly, interval} is the only root of sum c_i t^i in the open interval; those
# probes are checked with classify_at_root. Here t0 = sqrt5 - 2:
# R(t0)(1,0) = (2,1)/sqrt5, R(t0)(0,1) = (-1,2)/sqrt5.
probes:
  # Into the corner, flush on both walls: b0 = a3 (v0/vee.e2, v0/vee.e3,
  # e0/vee.v3, e3/vee.v3), b1 = (4,2)/sqrt5 on the floor, b3 = (-2,4)/sqrt5 on
  # the wall. Gradients (-4,8,0), (-4,8,8 sqrt5), (8,4,-8 sqrt5), ...: rank 3.
  - configuration: [0, 0, {poly: [-1, 4, 1], interval: [0, 1]}]
    class: contact
    contacts: [e0/vee.v3, e3/vee.v3, v0/vee.e2, v0/vee.e3, v1/vee.e2, v3/vee.e3]
    order: 3
  # Flush on the floor only: p = (1, 1/2) on the floor line, b1 = p + (4,2)/sqrt5
  # still on e2. Gradients (-4,8,0), (-4,8,8 sqrt5): rank 2.
  - configuration: [1, "1/2", {poly: [-1, 4, 1], interval: [0, 1]}]
    class: contact
    contacts: [v0/vee.e2, v1/vee.e2]
    order: 2
  # Flush on the wall only: p = (-1/2, 1), b3 = p + (-2,4)/sqrt5 on e3.
  - configuration: ["-1/2", 1, {poly: [-1, 4, 1], interval: [0, 1]}]
    class: contact
    contacts: [v0/vee.e3, v3/vee.e3]
    order: 2
  # p = (0,1): in wedge coordinates s = 1/5, u = 2/5 > 0, away from both walls.
  - configuration: [0, 1, {poly: [-1, 4, 1], interval: [0, 1]}]
    class: free
  # p = (1, -1/2): u = -2/5 < 0, b0 inside the solid below the floor.
  - configuration: [1, "-1/2", {poly: [-1, 4, 1], interval: [0, 1]}]
    class: obstacle
  # The same corner at phi = 0 (rational): the axis-aligned square wedged
  # between the walls with b0 = (-2/5, 4/5) on the wall and b1 = (8/5, 4/5) on
  # the floor. Gradients (8,4,0), (-4,8,16): rank 2.
  - configuration: ["-2/5", "4/5", 0]
    class: contact
    contacts: [v0/vee.e3, v1/vee.e2]
    order: 2
  # phi = 0 at the corner itself: the edge e0 along (1,0) dips under the floor.
  - configuration: [0, 0, 0]
    class: obstacle
