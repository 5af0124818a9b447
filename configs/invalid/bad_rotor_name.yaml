# A rotor name is a key of summary.json and a file name: an empty one had made summary.json invalid
# JSON with status "ok".
# expect: bad_rotor_name.yaml:6:3: error: rotors.: '' is not a valid rotor name
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  "": {hub: [0, 0, 0], rotation: ccw, rpm: 1250, blades: 2, radius: 1.143, chord: 0.1905, airfoil: ../../data/airfoils/naca0012.csv}
