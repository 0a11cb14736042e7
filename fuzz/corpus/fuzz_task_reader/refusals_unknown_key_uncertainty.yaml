# expect: 11:3 uncertainty.moving_shap
# misspelt uncertainty entry
format: 1
static:
  - name: table
    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
uncertainty:
  moving_shap: 0.05
