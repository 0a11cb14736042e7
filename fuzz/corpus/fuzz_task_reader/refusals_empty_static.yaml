# expect: 4:9 static
# no static objects
format: 1
static: []
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
