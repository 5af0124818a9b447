# A plugin's own cross-check (Params::fail) is reported at the key's file:line like schema errors.
# expect: trim_unknown_rotor.yaml:7:11: error: trim.rotors: no rotor named 'uper'
# expect: hint: rotors: upper, lower
extends: ../examples/coaxial_hover.yaml
trim:
  type: thrust
  rotors: [uper, lower]
