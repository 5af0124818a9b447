# Coaxial rotor in hover, torque-balanced: geometry after Harrington (1951) rotor 2
# (NACA TN 2318; shared/data/README.md §2.1): two 2-bladed rigid rotors, R = 3.81 m (12.5 ft),
# constant chord 0.457 m (18 in), spacing 0.16R = 0.61 m, untwisted, tip speed 152.4 m/s (500 ft/s).
# Section: NACA 0012 table (the real blades are thick 4-digit sections, t/c 31% root to 15% tip).
# The thrust trim drives the combined C_T to 0.008 and the yawing moment to zero with the
# differential collective; the upper rotor turns anticlockwise seen from above, the lower clockwise.
name: coaxial_hover_harrington2
flight:
  density: 1.225
reference:
  rotor: lower
  point: [0, 0, 0]
rotors:
  upper:
    hub: [0, 0, 0.6096]
    rotation: ccw
    tip_speed: 152.4
    blades: 2
    phase_deg: 0
    radius: 3.81
    root_cutout: 0.13
    chord: 0.4572
    airfoil: ../../data/airfoils/naca0012.csv
    collective_deg: 10   # deliberately unbalanced start: the trim finds the differential
  lower:
    hub: [0, 0, 0]
    rotation: cw
    tip_speed: 152.4
    blades: 2
    phase_deg: 0
    radius: 3.81
    root_cutout: 0.13
    chord: 0.4572
    airfoil: ../../data/airfoils/naca0012.csv
    collective_deg: 6
blade:
  type: blade_element
  stations: 30
wake:
  type: uniform_inflow
  coaxial: combined
  induced_power_factor: 1.15   # Leishman §2.9 / §3.3: non-uniform inflow allowance
trim:
  type: thrust
  target_ct: 0.008
  rotors: [upper, lower]
  torque_balance: true
  time_constant_revs: 1.0
  tolerance: 1.0e-7
time:
  revolutions: 30
  steps_per_rev: 24
  average_revs: 1
