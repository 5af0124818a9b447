# A misspelt top-level block.
# expect: unknown_block.yaml:5:1: error: wakes: unknown top-level block
# expect: hint: did you mean 'wake'?
extends: ../validation/caradonna_tung_hover.yaml
wakes: {type: uniform_inflow}
