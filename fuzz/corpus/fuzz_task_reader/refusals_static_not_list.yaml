# expect: 4:9 static
# static is a map
format: 1
static: {name: table}
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
