# expect: 10:9 start.configuraton
# misspelt start key
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
start: {configuraton: [0, 50, 0]}
