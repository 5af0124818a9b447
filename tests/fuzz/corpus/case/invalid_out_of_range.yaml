# A value outside its declared range.
# expect: out_of_range.yaml:6:18: error: rotors.rotor.root_cutout: value 1.5 is out of range: must be in [0, 0.95]
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    root_cutout: 1.5
