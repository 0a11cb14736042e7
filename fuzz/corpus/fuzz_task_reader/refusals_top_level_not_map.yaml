# expect: 3:1 (top level)
# the top level is a list
- format: 1
