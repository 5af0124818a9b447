# ABC-type coaxial main rotor alone, trimmed in level flight at μ = 0.15 (reference study §2.2,
# §2.8, table 2.1; configuration 1 of the reductionist study, table A.1).
# Every assumption where the study is silent is marked ASSUMED and explained in
# docs/abc_configuration.md.
#
# Geometry (study): 2 × 3 blades, R = 5.5 m, hub separation 0.139R (table 2.2: 0.2610ℓ − 0.1930ℓ
# = 0.068ℓ = 0.1387R with ℓ = 2.04R), NACA 23012 throughout, root cut-out 0.12R, 2:1 linear taper,
# −10° non-linear twist, shaft tilted 4° forward, upper rotor anticlockwise and lower clockwise
# seen from above, blade 0 of both rotors at ψ = 0 (downstream, +x) at t = 0 so that the blades
# overlap at ψ = 0 (over the tail). Origin and moment reference: lower hub centre.
# ASSUMED: Ω = 345 rpm (XH-59A hover/low-speed rpm quoted in study §2.2) → ΩR = 198.7 m/s,
#   V∞ = 29.8 m/s at μ = 0.15.
# ASSUMED: solidity 0.127 is that of the whole coaxial system (6 blades), i.e. 0.0635 per rotor;
#   σ = Nb c(0.75R)/(πR) → c(0.75R) = 0.3657 m, c_root = 0.5696 m, c_tip = 0.2848 m (2:1).
# ASSUMED: twist law with a twist rate growing linearly from root to tip (tip rate 1.5 × root
#   rate), −10° from 0.12R to R, zero at 0.75R (the collective reference).
# ASSUMED: "the same cyclic on both rotors" = the same swashplate tilt in the fixed frame: θ1c
#   (ψ = 0 aft for both rotors) enters both with +1; the lateral cyclic `theta1s` (more pitch on
#   the starboard side) enters the upper rotor's sin ψ with +1 and the lower rotor's with −1,
#   since the lower rotor's ψ = 90° points to port. With equal own-azimuth coefficients the two
#   rolling moments would cancel and roll could not be trimmed.
# Isolated rotor trim (table A.1: C_T = 0.012, C_My = 0): vertical force, roll, pitch and yaw;
# the longitudinal force is not trimmed (no propulsor; the 4° shaft tilt gives what it gives).
name: abc_isolated_rotor
flight:
  density: 1.225
  advance_ratio: 0.15
reference:
  rotor: lower
  point: [0, 0, 0]
rotors:
  upper:
    hub: [-0.05322, 0, 0.76110]   # 0.068ℓ = 0.76296 m along the 4°-tilted shaft from the lower hub
    shaft_tilt_deg: 4
    rotation: ccw
    rpm: 345
    blades: 3
    phase_deg: 0
    radius: 5.5
    root_cutout: 0.12
    chord_root: 0.5696
    chord_tip: 0.2848
    twist_table_deg: [[0.12, 6.752], [0.30, 5.032], [0.50, 2.925], [0.65, 1.209], [0.75, 0.0],
                      [0.85, -1.260], [0.95, -2.572], [1.00, -3.248]]
    airfoil: ../../data/airfoils/naca23012.csv
  lower:
    hub: [0, 0, 0]
    shaft_tilt_deg: 4
    rotation: cw
    rpm: 345
    blades: 3
    phase_deg: 0
    radius: 5.5
    root_cutout: 0.12
    chord_root: 0.5696
    chord_tip: 0.2848
    twist_table_deg: [[0.12, 6.752], [0.30, 5.032], [0.50, 2.925], [0.65, 1.209], [0.75, 0.0],
                      [0.85, -1.260], [0.95, -2.572], [1.00, -3.248]]
    airfoil: ../../data/airfoils/naca23012.csv
blade:
  type: blade_element
  stations: 30
  spacing: cosine
wake:
  type: uniform_inflow
  coaxial: combined             # ideal momentum inflow (κ = 1); keys valid for prescribed_wake too
vehicle:
  controls: [collective_mean, collective_diff, theta1s, theta1c]
  initial_controls_deg: [9, 0, 0, 0]
  mixing:                      # rotor input = YAML value (0 here) + row · controls
    upper.theta0:  [1,  1, 0, 0]
    lower.theta0:  [1, -1, 0, 0]
    upper.theta1s: [0,  0, 1, 0]
    lower.theta1s: [0,  0, -1, 0]
    upper.theta1c: [0,  0, 0, 1]
    lower.theta1c: [0,  0, 0, 1]
trim:
  type: dynamic
  targets: [vehicle.CFz, vehicle.CMx, vehicle.CMy, vehicle.CMz]
  target: [0.012, 0, 0, 0]       # C_W = 0.012 (study §2.8)
  time_constant_revs: 1.0
  tolerance: 1.0e-5
  perturbation_deg: 0.5
  settle_revs: 0.5
  measure_revs: 1
time:
  revolutions: 24
  steps_per_rev: 68               # 68 = 4 × 17: whole propulsor revolutions every 4 main revs
  average_revs: 1
quick:
  blade.stations: 20
