# expect: 8:3 moving.vertices
# a moving part without vertices
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
