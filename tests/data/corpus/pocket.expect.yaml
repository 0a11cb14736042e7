# Probes of pocket.yaml, derived by hand.
probes:
  # Trapped in the cavity's lower left corner: b0 = a7 = (1,1) (four
  # contacts), b1 = (3,1) on the floor e6, b3 = (1,3) on the wall e7. Rank 3.
  - configuration: [2, 2, 0]
    class: contact
    contacts: [e0/pocket.v7, e3/pocket.v7, v0/pocket.e6, v0/pocket.e7, v1/pocket.e6, v3/pocket.e7]
    order: 3
  # In the middle of the cavity: free, but enclosed (a hole of the slice).
  - configuration: [3, 3, 0]
    class: free
  - configuration: [3, 3, "t=1/2"]
    class: free
  # Against the ceiling under the mouth: b2 = (4,5) on e4, b3 = (2,5) on e8,
  # the mouth's corners a4, a9 on the block's top edge e2. Slides in x: rank 2.
  - configuration: [3, 4, 0]
    class: contact
    contacts: [e2/pocket.v4, e2/pocket.v9, v2/pocket.e4, v3/pocket.e8]
    order: 2
  # Half way through the mouth: impossible, the block is wider.
  - configuration: [3, 6, 0]
    class: obstacle
  # Bridging the mouth on the top surface: b0 = (2,6) on e10, b1 = (4,6) on
  # e2, the mouth's top corners a3, a10 on the block's bottom edge e0.
  - configuration: [3, 7, 0]
    class: contact
    contacts: [e0/pocket.v10, e0/pocket.v3, v0/pocket.e10, v1/pocket.e2]
    order: 2
  - configuration: [3, 8, 0]
    class: free
# Slice expectations: at phi = 0 the cavity is the hole [2,4] x [2,4] of the
# C-obstacle. Its top y = 4 (block against the ceiling) is split where a
# block corner passes a mouth corner: x = 5/2 (b2 at a4) and x = 7/2 (b3 at a9).
slices:
  - orientation: 0
    edges:
      - {from: [2, 2], to: [4, 2], contacts: [v0/pocket.e6, v1/pocket.e6]}
      - {from: [2, 2], to: [2, 4], contacts: [v0/pocket.e7, v3/pocket.e7]}
      - {from: [4, 2], to: [4, 4], contacts: [v1/pocket.e5, v2/pocket.e5]}
      - {from: [2, 4], to: ["5/2", 4], contacts: [e2/pocket.v9, v3/pocket.e8]}
      - {from: ["5/2", 4], to: ["7/2", 4], contacts: [e2/pocket.v4, e2/pocket.v9, v2/pocket.e4, v3/pocket.e8]}
      - {from: ["7/2", 4], to: [4, 4], contacts: [e2/pocket.v4, v2/pocket.e4]}
