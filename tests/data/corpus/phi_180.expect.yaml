# Probes of phi_180.yaml, derived by hand. At t = inf, J R b = -J b.
probes:
  # Upside down on the table, key [-1,1] x [0,1]: its top edge e2 (moved
  # b2 = (-1,0), b3 = (1,0)) lies on the table. Gradients (0,10,-20), (0,10,0).
  - configuration: [1, 2, "t=inf"]
    class: contact
    contacts: [v2/table.e2, v3/table.e2]
    order: 2
  # The same orientation written in degrees.
  - configuration: [1, 2, 180]
    class: contact
    contacts: [v2/table.e2, v3/table.e2]
    order: 2
  - configuration: [1, 2, -180]
    class: contact
    contacts: [v2/table.e2, v3/table.e2]
    order: 2
  # Key [5,7] x [0,1]: moved b2 = (5,0) = a2 (vertex on vertex, the key's
  # edges continue the table's top and right edges). Rank 2.
  - configuration: [7, 2, "t=inf"]
    class: contact
    contacts: [e1/table.v2, e2/table.v2, v2/table.e1, v2/table.e2]
    order: 2
  # Key [4,6] x [0,1] over the table's corner: b2 = (4,0) on e2, a2 = (5,0)
  # on the moved edge e2. Gradients (0,10,-20), (0,2,-2): rank 2.
  - configuration: [6, 2, "t=inf"]
    class: contact
    contacts: [e2/table.v2, v2/table.e2]
    order: 2
  # Key [-7,-5] x [0,1]: b3 = (-5,0) = a3.
  - configuration: [-5, 2, "t=inf"]
    class: contact
    contacts: [e2/table.v3, e3/table.v3, v3/table.e2, v3/table.e3]
    order: 2
  # Key [-6,-4] x [0,1]: b3 = (-4,0) on e2, a3 = (-5,0) on the moved e2.
  - configuration: [-4, 2, "t=inf"]
    class: contact
    contacts: [e2/table.v3, v3/table.e2]
    order: 2
  # Under the table, key [-1,1] x [-3,-2]: moved b0 = (1,-2), b1 = (-1,-2) on e0.
  - configuration: [1, -1, "t=inf"]
    class: contact
    contacts: [v0/table.e0, v1/table.e0]
    order: 2
  # The same gripper position at phi = 0: key [1,3] x [0,1] on the top.
  - configuration: [1, -1, 0]
    class: contact
    contacts: [v0/table.e2, v1/table.e2]
    order: 2
  - configuration: [1, "21/10", "t=inf"]
    class: free
  - configuration: [1, "19/10", "t=inf"]
    class: obstacle
  - configuration: [1, 2, 0]
    class: free
