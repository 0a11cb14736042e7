# Probes of vertex_on_vertex.yaml, derived by hand.
probes:
  # b0 = a2 = (2,2), square [2,3] x [2,3] diagonal to the post. All four
  # gradients have phi-component 0 (the pinned point is the gripper origin):
  # (2,0,0), (0,2,0), (0,1,0), (1,0,0): rank 2.
  - configuration: [2, 2, 0]
    class: contact
    contacts: [e0/post.v2, e3/post.v2, v0/post.e1, v0/post.e2]
    order: 2
  # b2 = (1,1) on a0 = (0,0): p = (-1,-1). Gradients (0,-2,-2), (-2,0,2),
  # (-1,0,1), (0,-1,-1): rank 2 even though the pinned point is not the origin.
  - configuration: [-1, -1, 0]
    class: contact
    contacts: [e1/post.v0, e2/post.v0, v2/post.e0, v2/post.e3]
    order: 2
  # Vertex on vertex plus a flush face: p = (2,1), square [2,3] x [1,2],
  # b3 = a2, b0 = (2,1) on e1. v3/post.e1 (2,0,-2) adds the phi direction: rank 3.
  - configuration: [2, 1, 0]
    class: contact
    contacts: [e2/post.v2, e3/post.v2, v0/post.e1, v3/post.e1, v3/post.e2]
    order: 3
  # Turned by t = 1/2 (53.13 deg) about the touching vertex: the square's
  # wedge at b0 (53..143 deg) still misses the post's (180..270 deg).
  - configuration: [2, 2, "t=1/2"]
    class: contact
    contacts: [e0/post.v2, e3/post.v2, v0/post.e1, v0/post.e2]
    order: 2
  # Turned by -90 deg: square [2,3] x [1,2] with b1 = (2,1) on e1, flush. Rank 3.
  - configuration: [2, 2, "t=-1"]
    class: contact
    contacts: [e0/post.v2, e3/post.v2, v0/post.e1, v0/post.e2, v1/post.e1]
    order: 3
  - configuration: [2, 2, -90]
    class: contact
    contacts: [e0/post.v2, e3/post.v2, v0/post.e1, v0/post.e2, v1/post.e1]
    order: 3
  # Turned by +90 deg: square [1,2] x [2,3] flush on the top, b3 = (1,2) on e2.
  - configuration: [2, 2, "t=1"]
    class: contact
    contacts: [e0/post.v2, e3/post.v2, v0/post.e1, v0/post.e2, v3/post.e2]
    order: 3
  # b0 at a2 but turned by 180 deg (t = inf) or 126.87 deg (t = 2): the
  # wedges overlap, so vertex on vertex is no contact here.
  - configuration: [2, 2, "t=inf"]
    class: obstacle
  - configuration: [2, 2, "t=2"]
    class: obstacle
  # On the top face, half over the edge: b0 = (3/2, 2) on e2, a2 on moved e0.
  # Gradients (0,2,0), (0,1,1/2): rank 2.
  - configuration: ["3/2", 2, 0]
    class: contact
    contacts: [e0/post.v2, v0/post.e2]
    order: 2
  - configuration: [2, "21/10", 0]
    class: free
  - configuration: ["3/2", "3/2", 0]
    class: obstacle
  # Near miss: b0 1e-13 to the right of a2, nothing touches.
  - configuration: ["2.0000000000001", 2, 0]
    class: free
