# Probes of u_shaped_part.yaml, derived by hand.
probes:
  # The peg fills the notch: moved notch [-1,1] x [-1,1]. Inner corners b2, b3
  # on the peg's corners a3, a2 (four contacts each), b1 = (-1,-1) on e3,
  # b4 = (1,-1) on e1. Gradients (-4,0,0), (-4,0,8), (0,2,-2), ...: rank 3.
  - configuration: [0, -1, 0]
    class: contact
    contacts: [e1/peg.v3, e2/peg.v2, e2/peg.v3, e3/peg.v2, v1/peg.e3, v2/peg.e2, v2/peg.e3,
               v3/peg.e1, v3/peg.e2, v4/peg.e1]
    order: 3
  # Raised by 1: notch [-1,1] x [0,2], walls flush with the peg's sides for
  # y in [0,1], ceiling above the peg. The peg's top corners lie on the inner
  # walls. The U can slide up and down only: rank 2.
  - configuration: [0, 0, 0]
    class: contact
    contacts: [e1/peg.v3, e3/peg.v2, v1/peg.e3, v4/peg.e1]
    order: 2
  - configuration: [0, "1/2", 0]
    class: contact
    contacts: [e1/peg.v3, e3/peg.v2, v1/peg.e3, v4/peg.e1]
    order: 2
  # Left leg standing exactly on the peg's top: leg bottom (-1,1) -> (1,1) =
  # peg top. Eight contacts, v1/peg.e1 (4,0,0): rank 3.
  - configuration: [2, 1, 0]
    class: contact
    contacts: [e0/peg.v2, e0/peg.v3, e1/peg.v2, e7/peg.v3, v0/peg.e2, v0/peg.e3, v1/peg.e1,
               v1/peg.e2]
    order: 3
  # Turning with the peg in the notch: b1 = (-99/101, -20/101) is in the peg.
  - configuration: [0, 0, "t=1/10"]
    class: obstacle
  # Notch shifted right by 1/2: the left leg overlaps the peg.
  - configuration: ["1/2", 0, 0]
    class: obstacle
  # Pushed down too far: the notch ceiling (y = 1/2) cuts the peg.
  - configuration: [0, "-3/2", 0]
    class: obstacle
  # Lifted clear of the peg.
  - configuration: [0, 3, 0]
    class: free
