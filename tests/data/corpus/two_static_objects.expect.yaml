# Probes of two_static_objects.yaml, derived by hand. Floor-top gradients:
# v0 (0,10,-10), v1 (0,10,10).
probes:
  # Flush on the floor left of the beam, block [1,3] x [0,1].
  - configuration: [2, 0, 0]
    class: contact
    contacts: [v0/floor.e2, v1/floor.e2]
    order: 2
  # The same contact set right of the beam, block [7,9] x [0,1].
  - configuration: [8, 0, 0]
    class: contact
    contacts: [v0/floor.e2, v1/floor.e2]
    order: 2
  # Exactly under the beam, block [4,6] x [0,1]: touching both objects. b2, b3
  # are on the beam's corners c1, c0 (four contacts each), b0, b1 on the
  # floor. v3/beam.e3 has gradient (-1,0,1): rank 3.
  - configuration: [5, 0, 0]
    class: contact
    contacts: [e1/beam.v1, e2/beam.v0, e2/beam.v1, e3/beam.v0, v0/floor.e2, v1/floor.e2,
               v2/beam.e0, v2/beam.e1, v3/beam.e0, v3/beam.e3]
    order: 3
  # Half under the beam, block [7/2, 11/2] x [0,1]: b2 on the beam's bottom,
  # c0 = (4,1) on the block's top. Every gradient has x-component 0 (the
  # block can only slide): rank 2.
  - configuration: ["9/2", 0, 0]
    class: contact
    contacts: [e2/beam.v0, v0/floor.e2, v1/floor.e2, v2/beam.e0]
    order: 2
  # Block [2,4] x [0,1]: b2 = c0 (vertex on vertex) and b0, b1 on the floor.
  - configuration: [3, 0, 0]
    class: contact
    contacts: [e1/beam.v0, e2/beam.v0, v0/floor.e2, v1/floor.e2, v2/beam.e0, v2/beam.e3]
    order: 3
  # Block [0,2] x [0,1] at the floor's left end: b0 = a3 = (0,0) (four
  # contacts), b1 = (2,0) on the floor. v0/floor.e3 (-1,0,0): rank 3.
  - configuration: [1, 0, 0]
    class: contact
    contacts: [e0/floor.v3, e3/floor.v3, v0/floor.e2, v0/floor.e3, v1/floor.e2]
    order: 3
  # On top of the beam, exactly spanning it: b0 = c3 = (4,2), b1 = c2 = (6,2):
  # eight contacts. v1/beam.e1 (1,0,0): rank 3.
  - configuration: [5, 2, 0]
    class: contact
    contacts: [e0/beam.v2, e0/beam.v3, e1/beam.v2, e3/beam.v3, v0/beam.e2, v0/beam.e3,
               v1/beam.e1, v1/beam.e2]
    order: 3
  - configuration: [2, "1/10", 0]
    class: free
  - configuration: [5, "1/10", 0]
    class: obstacle
  # Turning in the slot: b0 = (5 - 99/101, -20/101) is in the floor.
  - configuration: [5, 0, "t=1/10"]
    class: obstacle
# Slice expectations: at phi = 0 the set {v0/floor.e2, v1/floor.e2} labels
# exactly two maximal edges, (1,0)-(3,0) and (7,0)-(9,0); the slit under the
# beam is the edge (3,0)-(5,0) with the beam contacts added.
slices:
  - orientation: 0
    edges:
      - {from: [1, 0], to: [3, 0], contacts: [v0/floor.e2, v1/floor.e2]}
      - {from: [7, 0], to: [9, 0], contacts: [v0/floor.e2, v1/floor.e2]}
      - {from: [3, 0], to: [5, 0], contacts: [e2/beam.v0, v0/floor.e2, v1/floor.e2, v2/beam.e0]}
      - {from: [5, 0], to: [7, 0], contacts: [e2/beam.v1, v0/floor.e2, v1/floor.e2, v3/beam.e0]}
    count_edges_with: {contacts: [v0/floor.e2, v1/floor.e2], count: 2}
