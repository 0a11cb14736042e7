# expect: 10:19 goal.contacts[0]
# an index with a leading zero
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
goal: {contacts: [v0/table.e02]}
