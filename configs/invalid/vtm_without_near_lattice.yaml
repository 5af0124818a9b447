# The vtm takes its vorticity from the rows a blade model's near lattice releases; blade_element
# keeps none, so the rotor would feel no induced velocity (C_T 3.7 times the measured on this case).
# expect: caradonna_tung_hover.yaml:22:3: error: blade.type: the vtm wake takes its vorticity from the rows a blade model's near lattice releases, and blade_element keeps no near lattice: the rotor would feel no induced velocity
# expect: hint: use a lifting line that releases its wake: blade: {type: weissinger_l, near_wake_closure: closed} (configs/presets/wake/vtm.yaml)
extends: ../validation/caradonna_tung_hover.yaml
remove: [wake]
blade:
  tip_loss: none
wake:
  type: vtm
