# quick: must be a block of path: value overrides.
# expect: quick_wrong_type.yaml:4:8: error: quick: expected a block of path: value overrides
extends: ../validation/caradonna_tung_hover.yaml
quick: [time.revolutions, 2]
