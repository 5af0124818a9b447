# A value that is not one of the allowed choices.
# expect: bad_choice.yaml:7:15: error: rotors.rotor.rotation: 'clockwise' is not a valid choice
# expect: hint: valid choices: ccw, cw
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    rotation: clockwise
