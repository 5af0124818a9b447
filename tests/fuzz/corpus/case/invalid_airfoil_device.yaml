# An airfoil path to a device is refused at its key (reading /dev/zero had never ended).
# expect: airfoil_device.yaml:6:14: error: rotors.rotor.airfoil: not a regular file: '/dev/zero'
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    airfoil: /dev/zero
