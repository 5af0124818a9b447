# A rotor without its required radius (reported at the rotor block).
# expect: missing_required.yaml:8:5: error: rotors.rotor.radius: missing required key (double, m)
blade: {type: blade_element}
wake: {type: uniform_inflow}
time: {revolutions: 1}
rotors:
  rotor:
    hub: [0, 0, 0]
    blades: 2
    rpm: 1000
    chord: 0.1
    airfoil: ../../data/airfoils/naca0012.csv
