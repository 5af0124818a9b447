# An unknown plugin type: the valid types are listed.
# expect: unknown_wake_type.yaml:5:14: error: wake: unknown WakeModel type 'uniform'
# expect: hint: did you mean 'uniform_inflow'? Known:
extends: ../validation/caradonna_tung_hover.yaml
wake: {type: uniform}
