# expect: 11:20 uncertainty.force_threshold
# force_threshold needs 2 entries
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  force_threshold: [1, 20, 3]
