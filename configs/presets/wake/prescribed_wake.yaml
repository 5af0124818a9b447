# Presets of the prescribed_wake, one per blade model (docs/prescribed_wake.md, "Presets").
# Applied when --set switches wake.type to prescribed_wake, or blade.type while the wake is
# prescribed_wake (docs/configuration.md, "Switching models"). The prescribed tip and root
# filaments start where the blade's open near lattice ends.
weissinger_l:
  blade:
    near_wake_deg: 60
    near_wake_closure: open
  wake:
    hover_model: kocurek_tangler
  fitted:
    blade.near_wake_deg:
      experiment: Caradonna & Tung 1981 (NASA TM-81232), C_T at 8 deg
      note: "C_T on that case rises with the lattice length (15 deg -26.5 %, 30 deg -12.5 %, 60 deg -2.0 %, 120 deg +4.0 %); 60 deg as with the vtm"
    wake.hover_model:
      experiment: Caradonna & Tung 1981 (NASA TM-81232), C_T at 8 deg
      note: "kocurek_tangler over the default landgrebe (-41 % on that case with a 30 deg lattice)"
blade_element:
  note: >-
    prescribed_wake with blade_element doubles C_T on Caradonna-Tung (filaments from the blade
    itself, no near lattice; status implausible), so this preset switches the blade model to
    weissinger_l
  blade:
    type: weissinger_l
    panels: 20
    spacing: cosine
    near_wake_deg: 60
    near_wake_closure: open
  wake:
    hover_model: kocurek_tangler
  fitted:
    blade.near_wake_deg:
      experiment: Caradonna & Tung 1981 (NASA TM-81232), C_T at 8 deg
      note: "C_T on that case rises with the lattice length (15 deg -26.5 %, 30 deg -12.5 %, 60 deg -2.0 %, 120 deg +4.0 %); 60 deg as with the vtm"
    wake.hover_model:
      experiment: Caradonna & Tung 1981 (NASA TM-81232), C_T at 8 deg
      note: "kocurek_tangler over the default landgrebe (-41 % on that case with a 30 deg lattice)"
