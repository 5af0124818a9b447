# A rotor whose advancing tip is supersonic: 1250 rpm on R = 1.143 m at 200 m/s gives M 1.03.
# expect: validation/caradonna_tung_hover.yaml:11:5: error: rotors.rotor: advancing-tip Mach number 1.027 is not below 1 (tip speed 149.6 m/s, in-plane flight speed 200 m/s, axial 0 m/s, speed of sound 340.3 m/s); the blade and wake models are subsonic
extends: ../validation/caradonna_tung_hover.yaml
flight:
  speed: 200
rotors:
  rotor: {}
