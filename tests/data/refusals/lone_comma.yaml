# expect: 3:1 yaml
# a lone comma: yaml-cpp 0.7 LoadAll looped forever on it (docs/fuzzing.md)
,
