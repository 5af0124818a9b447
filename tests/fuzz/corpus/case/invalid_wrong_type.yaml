# A string where an integer is expected.
# expect: wrong_type.yaml:7:13: error: rotors.rotor.blades: expected an integer, got 'two'
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    radius: 1.143
    blades: two
