# Presets of the uniform_inflow wake, one per blade model (docs/uniform_inflow.md, "Presets").
# Applied when --set switches wake.type to uniform_inflow, or blade.type while the wake is
# uniform_inflow (docs/configuration.md, "Switching models"). Momentum inflow stands for the whole
# wake, so a blade model that keeps a near lattice leaves its end open and nothing is released.
blade_element:
  blade:
    tip_loss: prandtl            # the wake carries no tip vortex: Prandtl's factor stands for it
weissinger_l:
  blade:
    near_wake_deg: 30            # the lattice gives the tip loss; momentum inflow the far wake
    near_wake_closure: open
