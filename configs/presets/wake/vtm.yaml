# Presets of the vtm wake, one per blade model (docs/vtm.md, "Presets"). Applied when --set
# switches wake.type to vtm, or blade.type while the wake is vtm (docs/configuration.md,
# "Switching models"). The VTM takes its vorticity from the blade model: the rows the near
# lattice releases, closed rings, deposited into the cells.
weissinger_l:
  blade:
    near_wake_deg: 60            # docs/vtm.md: 30 deg moved C_T +5.7 % from R/16 to R/24, 60 deg +1.6 %
    near_wake_closure: closed
blade_element:
  note: >-
    blade_element keeps no near lattice and releases no vorticity, so in the vtm it would see no
    induced velocity at all; this preset switches the blade model to weissinger_l
  blade:
    type: weissinger_l
    panels: 20
    spacing: cosine
    near_wake_deg: 60
    near_wake_closure: closed
