name: &n anchors
description: *n
rotors:
  a: &r {radius: 1.143, chord: 0.1905, blades: 2, rpm: 1250, airfoil: ../../data/airfoils/naca0012.c81, collective_deg: 8}
  b:
    <<: *r
    hub: [0, 0, 1]
wake: {type: uniform_inflow}
blade: {type: blade_element}
time: {revolutions: 2, steps_per_rev: 36}
