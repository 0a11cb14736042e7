# expect: 10:32 goal.contacts[1]
# a contact listed twice
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
goal: {contacts: [v0/table.e2, v0/table.e2]}
