# expect: cyclic_a.yaml:3:10: error: extends: cyclic extends:
extends: ../invalid/cyclic_a.yaml
