# Caradonna & Tung (1981), NASA TM-81232: two-bladed untwisted NACA 0012 model rotor in hover,
# collective 8 deg, 1250 rpm (M_tip 0.439). Measured C_T = 0.00459 (shared/data/README.md §1.2).
# Geometry: R = 1.143 m, c = 0.1905 m (AR 6), sigma = 0.1061; lifting section from r = 0.1905 m
# (r/R = 0.167, Rotare config); precone 0.5 deg neglected.
name: caradonna_tung_hover_8deg
flight:
  density: 1.225
  speed_of_sound: 340.29
rotors:
  rotor:
    hub: [0, 0, 0]
    rotation: ccw
    rpm: 1250
    blades: 2
    radius: 1.143
    root_cutout: 0.1667
    chord: 0.1905
    twist_deg: 0
    airfoil: ../../data/airfoils/naca0012.csv
    collective_deg: 8
blade:
  type: blade_element
  stations: 40
wake:
  type: uniform_inflow
  # induced-power factor kappa = 1.15: the usual allowance for the non-uniform inflow of a real
  # rotor in uniform-inflow momentum theory (Leishman, Principles of Helicopter Aerodynamics, 2nd
  # ed., §2.9 and §3.3). With kappa = 1 the untwisted blade over-predicts C_T by ~25 %.
  induced_power_factor: 1.15
trim:
  type: fixed_controls
time:
  revolutions: 10
  steps_per_rev: 36
  average_revs: 1
