# expect: 1:1 format
# an empty task file
