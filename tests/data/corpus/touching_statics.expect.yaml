# Probes of touching_statics.yaml, derived by hand.
probes:
  # Block [1,3] x [2,3] straddling the seam on top: b0 on left.e2, b1 on
  # right.e2, both coincident corners on the block's bottom edge. Rank 2.
  - configuration: [2, 2, 0]
    class: contact
    contacts: [e0/left.v2, e0/right.v3, v0/left.e2, v1/right.e2]
    order: 2
  # Block [2,4] x [2,3]: b0 = (2,2) is on both objects' corners (left.e1,
  # left.e2, right.e2, right.e3; both corners on the block's e0 and e3),
  # b1 = (4,2) = right.a2. Twelve contacts, rank 3.
  - configuration: [3, 2, 0]
    class: contact
    contacts: [e0/left.v2, e0/right.v2, e0/right.v3, e1/right.v2, e3/left.v2, e3/right.v3,
               v0/left.e1, v0/left.e2, v0/right.e2, v0/right.e3, v1/right.e1, v1/right.e2]
    order: 3
  # Under the seam, block [1,3] x [-1,0]: its top edge on both bottoms.
  - configuration: [2, -1, 0]
    class: contact
    contacts: [e2/left.v1, e2/right.v0, v2/right.e0, v3/left.e0]
    order: 2
  - configuration: [2, 1, 0]
    class: obstacle
  - configuration: [2, 3, 0]
    class: free
