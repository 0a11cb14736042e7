# expect: 13:7 goal.contacts[1]
# the block has vertices 0..3
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
goal:
  contacts:
    - v0/table.e2
    - v4/table.e2
