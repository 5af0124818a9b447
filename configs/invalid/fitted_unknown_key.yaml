# A fitted: entry must name a value of the case and the experiment it was chosen on.
# expect: fitted_unknown_key.yaml:6:3: error: fitted.wake.contracton: no such key in the case
# expect: fitted_unknown_key.yaml:7:23: error: fitted.rotors.rotor.chord: needs experiment: the experiment the value was chosen on
extends: ../validation/caradonna_tung_hover.yaml
fitted:
  wake.contracton: {experiment: x}
  rotors.rotor.chord: {note: chosen}
