# Probes of the default task examples/block_corner.yaml, derived by hand.
# corner: floor e2 (200,0) -> (0,0) (nu = (0,200)), wall e3 (0,0) -> (0,150)
# (nu = (150,0)); block [-50,50] x [-25,25] about the gripper.
task: examples/block_corner.yaml
probes:
  # The goal: lower left vertex in the corner, both faces flush. Gradients
  # (0,200,-10000), (0,200,10000), (150,0,3750), (150,0,-3750), ...: rank 3.
  - configuration: [50, 25, 0]
    class: contact
    contacts: [e0/corner.v3, e3/corner.v3, v0/corner.e2, v0/corner.e3, v1/corner.e2, v3/corner.e3]
    order: 3
  # Flush on the floor only.
  - configuration: [60, 25, 0]
    class: contact
    contacts: [v0/corner.e2, v1/corner.e2]
    order: 2
  # Flush on the wall only.
  - configuration: [50, "251/10", 0]
    class: contact
    contacts: [v0/corner.e3, v3/corner.e3]
    order: 2
  # Flush on the floor with b1 at the floor's far end a2 = (200,0).
  - configuration: [150, 25, 0]
    class: contact
    contacts: [e0/corner.v2, e1/corner.v2, v0/corner.e2, v1/corner.e1, v1/corner.e2]
    order: 3
  # The start configuration (free), and small offsets of the goal.
  - configuration: [90, 70, -15]
    class: free
  - configuration: [60, 26, 0]
    class: free
  - configuration: [49, 25, 0]
    class: obstacle
  - configuration: [50, 25, 1]
    class: obstacle
  # Near miss: lifted 1e-12 off the floor, still flush on the wall.
  - configuration: [50, "25.000000000001", 0]
    class: contact
    contacts: [v0/corner.e3, v3/corner.e3]
    order: 2
