# Two cases that extend each other.
# expect: cyclic_b.yaml:2:10: error: extends: cyclic extends:
extends: ../invalid/cyclic_b.yaml
