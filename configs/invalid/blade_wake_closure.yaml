# weissinger_l's default closed lattice under the prescribed wake (issue 16: it had run "ok" with
# C_T -0.00261): the wake starts its own filaments where the lattice ends, so the lattice must be open.
# expect: error: blade.near_wake_closure: the prescribed_wake wake needs the near lattice open (it starts its own filaments where the lattice ends; a kept shed side would be a spurious spanwise vortex)
# expect: hint: set near_wake_closure: open
extends: ../validation/caradonna_tung_hover.yaml
remove: [blade.stations, wake.induced_power_factor]
blade: {type: weissinger_l}
wake: {type: prescribed_wake}
