# An airfoil file that does not exist.
# expect: missing_airfoil.yaml:6:14: error: rotors.rotor.airfoil: file not found: 'configs/invalid/no_such_table.csv'
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    airfoil: ../invalid/no_such_table.csv
