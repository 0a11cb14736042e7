# Probes of collinear_edges.yaml, derived by hand. Top-face gradients: nu = (0,3)
# for both e2 and e3; v0, v1, v2 give (0,3,-3), (0,3,0), (0,3,3).
probes:
  # Straight vertex on straight vertex, flush: b1 = a3 = (3,2), key bottom
  # [2,4] on y = 2. b1 occurs on both e2 and e3, a3 on both e0 and e1. The
  # key can slide: rank 2.
  - configuration: [3, 2, 0]
    class: contact
    contacts: [e0/slab.v3, e1/slab.v3, v0/slab.e3, v1/slab.e2, v1/slab.e3, v2/slab.e2]
    order: 2
  # b0 = a3, flush (bottom [3,5]): a3 is also on the key's side e4
  # (3,3) -> (3,2), gradient (1,0,0): rank 3.
  - configuration: [4, 2, 0]
    class: contact
    contacts: [e0/slab.v3, e4/slab.v3, v0/slab.e2, v0/slab.e3, v1/slab.e2, v2/slab.e2]
    order: 3
  # b2 = a3, flush (bottom [1,3]): a3 on the key's side e2 (3,2) -> (3,3),
  # gradient (-1,0,0): rank 3.
  - configuration: [2, 2, 0]
    class: contact
    contacts: [e1/slab.v3, e2/slab.v3, v0/slab.e3, v1/slab.e3, v2/slab.e2, v2/slab.e3]
    order: 3
  # Tilted by t = -1/3 (cos 4/5, sin -3/5), the lowest vertex b2 on the
  # straight static vertex: p = (11/5, 13/5); moved b0 = (7/5,16/5),
  # b1 = (11/5,13/5), b3 = (18/5,14/5), b4 = (2,4) all above y = 2. The two
  # type-1 contacts share one gradient (0,3,12/5); with (3/5,4/5,1) and
  # (-4/5,3/5,0) the rank is 2.
  - configuration: ["11/5", "13/5", "t=-1/3"]
    class: contact
    contacts: [e1/slab.v3, e2/slab.v3, v2/slab.e2, v2/slab.e3]
    order: 2
  # The moving straight vertex on the static corner a2 = (6,2), key turned by
  # -90 deg: key [6,7] x [1,3], b1 = a2, b2 = (6,1) on e1. Gradients (2,0,0),
  # (2,0,2), (0,3,0): rank 3.
  - configuration: [6, 2, "t=-1"]
    class: contact
    contacts: [e0/slab.v2, e1/slab.v2, v1/slab.e1, v1/slab.e2, v2/slab.e1]
    order: 3
  # Flush in the middle of e3: bottom [0,2] with b0 = a4 = (0,2) the left corner.
  - configuration: [1, 2, 0]
    class: contact
    contacts: [e0/slab.v4, e4/slab.v4, v0/slab.e3, v0/slab.e4, v1/slab.e3, v2/slab.e3]
    order: 3
  # Flush on e2 only (bottom [7/2, 11/2]), away from the straight vertex.
  - configuration: ["9/2", 2, 0]
    class: contact
    contacts: [v0/slab.e2, v1/slab.e2, v2/slab.e2]
    order: 2
  # b1 on the top face and the key tilted: b0 = (1/5, 7/5) is inside the slab.
  - configuration: [1, 2, "t=1/3"]
    class: obstacle
  - configuration: [3, "21/10", 0]
    class: free
  - configuration: [3, "19/10", 0]
    class: obstacle
