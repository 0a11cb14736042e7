# expect: 10:19 goal.contacts[0]
# the table has vertices 0..3
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
goal: {contacts: [e1/table.v4]}
