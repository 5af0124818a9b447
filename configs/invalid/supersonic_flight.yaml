# A flight speed beyond the speed of sound (1e5 m/s had run "ok" with the VTM, C_T -5.5e5).
# expect: supersonic_flight.yaml:5:10: error: flight.speed: flight Mach number V/a = 1e+05/340.3 = 293.9 is not below 1; the blade, body and wake models are subsonic
extends: ../validation/caradonna_tung_hover.yaml
flight:
  speed: 1.0e5
