# Probes of nonconvex_pair.yaml, derived by hand.
probes:
  # Seated in the slot: b0 = a9, b1 = a8 (four contacts each), b2 = (3,2) on
  # e7, b5 = (1,3) = a10 (four contacts). Rank 3.
  - configuration: [1, 1, 0]
    class: contact
    contacts: [e0/comb.v8, e0/comb.v9, e1/comb.v8, e4/comb.v10, e5/comb.v10, e5/comb.v9,
               v0/comb.e8, v0/comb.e9, v1/comb.e7, v1/comb.e8, v2/comb.e7, v5/comb.e10, v5/comb.e9]
    order: 3
  # Lifted by 1/2 in the slot: b0 on e9, b1 and b2 on e7, a10 = (1,3) on the
  # L's left side e5. Only y is free: rank 2.
  - configuration: [1, "3/2", 0]
    class: contact
    contacts: [e5/comb.v10, v0/comb.e9, v1/comb.e7, v2/comb.e7]
    order: 2
  - configuration: [2, 4, 0]
    class: free
  - configuration: ["3/2", 1, 0]
    class: obstacle
