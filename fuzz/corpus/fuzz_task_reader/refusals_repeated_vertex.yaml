# expect: 9:33 moving.vertices[2]
# vertex 2 repeats vertex 1
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, -5], [5, 5], [-5, 5]]
