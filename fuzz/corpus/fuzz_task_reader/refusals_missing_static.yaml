# expect: 3:1 static
# no static
format: 1
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
