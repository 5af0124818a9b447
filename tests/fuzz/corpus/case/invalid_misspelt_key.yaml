# A misspelt rotor key: reported with its file:line:col and a did-you-mean hint.
# expect: misspelt_key.yaml:8:5: error: rotors.rotor.radus: unknown key
# expect: hint: did you mean 'radius'?
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    radius: 1.143
    radus: 1.2
