# Probes of flush_rational.yaml, derived by hand from the geometry.
# At t = 1/3: R(1,0) = (4/5, 3/5), R(0,1) = (-3/5, 4/5).
# Gradients in (x, y, phi): type 1 (nu, nu . J R b); type 2 (-R mu, (J R mu) . (a - p)).
probes:
  # Block centred on the ramp face at p = (4,3): moved b0 = (16/5, 12/5) and
  # b1 = (24/5, 18/5) both lie on e2 (y = 3x/4); no static vertex on moved e0.
  # Gradients (-9,12,-15), (-9,12,15): rank 2 (flush = C-edge).
  - configuration: [4, 3, "t=1/3"]
    class: contact
    contacts: [v0/ramp.e2, v1/ramp.e2]
    order: 2
  # Flush with b1 exactly at the top vertex a2 = (12,9): p = (56/5, 42/5).
  # b1 = a2 gives v1/ramp.e1, v1/ramp.e2, e0/ramp.v2, e1/ramp.v2 (the block's
  # wedge at b1 spans 126.87..216.87 deg, the ramp's at a2 216.87..270 deg:
  # they share a ray only); b0 = (52/5, 39/5) on e2. v1/ramp.e1 has gradient
  # (9, 0, -27/5): rank 3.
  - configuration: ["56/5", "42/5", "t=1/3"]
    class: contact
    contacts: [e0/ramp.v2, e1/ramp.v2, v0/ramp.e2, v1/ramp.e1, v1/ramp.e2]
    order: 3
  # Flush with the bottom edge reaching past the low vertex a0 = (0,0): p = 0.
  # b1 = (4/5, 3/5) on e2, a0 on the moved edge e0 (b0 = (-4/5,-3/5) is off
  # the ramp). Gradients (-9,12,15) and (-6/5, 8/5, 0): rank 2.
  - configuration: [0, 0, "t=1/3"]
    class: contact
    contacts: [e0/ramp.v0, v1/ramp.e2]
    order: 2
  # Flush with b0 exactly on a0: p = (4/5, 3/5). b0 = a0 gives v0/ramp.e0,
  # v0/ramp.e2, e0/ramp.v0, e3/ramp.v0; b1 = (8/5, 6/5) on e2. v0/ramp.e0 has
  # gradient (0, -12, 48/5): rank 3.
  - configuration: ["4/5", "3/5", "t=1/3"]
    class: contact
    contacts: [e0/ramp.v0, e3/ramp.v0, v0/ramp.e0, v0/ramp.e2, v1/ramp.e2]
    order: 3
  # phi = 0: the block's lower right vertex b1 = (4,3) alone on the face
  # (b0 = (2,3) and b2 = (4,5) are above y = 3x/4). Order 1.
  - configuration: [3, 3, 0]
    class: contact
    contacts: [v1/ramp.e2]
    order: 1
  - configuration: [3, 3, "t=0"]
    class: contact
    contacts: [v1/ramp.e2]
    order: 1
  # Lifted by 1: every vertex above the face.
  - configuration: [4, 4, "t=1/3"]
    class: free
  # Lowered by 1: b0 = (16/5, 7/5) is inside the triangle.
  - configuration: [4, 2, "t=1/3"]
    class: obstacle
  # phi = 0 at p = (4,3): b0 = (3,3) is above the face but b1 = (5,3) is below it.
  - configuration: [4, 3, 0]
    class: obstacle
  # Far away.
  - configuration: [-10, 20, 45]
    class: free
  # Near misses, exact answers: lifted by 1e-12 (free), lowered by 1e-12
  # (obstacle: b0 is then inside the triangle), and turned past the flush
  # orientation by 1/(3e15) in t about p = (4,3), which drops b0 under the
  # face (obstacle). A float build with an absolute eps answers "contact"
  # here; the corpus test counts that, it does not fail on it.
  - configuration: [4, "3.000000000001", "t=1/3"]
    class: free
  - configuration: [4, "2.999999999999", "t=1/3"]
    class: obstacle
  - configuration: [4, 3, "t=1000000000000001/3000000000000000"]
    class: obstacle
