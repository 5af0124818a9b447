# Fragment (not a case by itself): the five-bladed pusher propulsor of the reference study
# (§2.4, tables 2.1–2.2) with the five-component trim of configuration 2 (§2.8). Extended, after
# a main-rotor case, by rotor_propulsor.yaml (blade-element strips) and rotor_propulsor_vtm.yaml
# (Weissinger-L blades in the VTM); the blade model is the case's.
# Propulsor (study): R_p = 0.28R = 1.54 m, 5 blades, chord 0.18R_p = 0.2772 m, NACA 0012,
# root cut-out 0.2R_p, 30° linear twist (pitch decreasing outboard), Ω_p = 4.25Ω, axis along x,
# pusher: thrust towards −x (forward); hub 1.0395ℓ aft and 0.0555ℓ above the nose (table 2.2),
# i.e. (0.657ℓ, 0, −0.1375ℓ) = (7.3715, 0, −1.5428) m from the lower hub.
# ASSUMED: the propulsor turns anticlockwise seen from ahead (clockwise seen from behind); its
#   ψ = 0 is straight up (+z). The shaft of the propulsor is not tilted.
# ASSUMED: the propulsor's twist is −30° from r = 0 to R_p, collective quoted at 0.75R_p.
# Trim (C_F* = [−C_D, C_W, 0, 0, 0] for CFx, CFz, CMx, CMy, CMz; lateral force untrimmed) with
# C_D = 0.00072 (flat-plate area 1/25 of the disk area, §2.8) and C_W = 0.012.
rotors:
  prop:
    hub: [7.3715, 0, -1.5428]
    axis: [-1, 0, 0]
    rotation: ccw
    rpm: 1466.25                  # 4.25 × 345
    blades: 5
    phase_deg: 0
    radius: 1.54
    root_cutout: 0.2
    chord: 0.2772
    twist_deg: -30
    airfoil: ../../data/airfoils/naca0012.csv
vehicle:
  controls: [collective_mean, collective_diff, theta1s, theta1c, prop_collective]
  initial_controls_deg: [9, 0, 0, 0, 14]
  mixing:
    upper.theta0:  [1,  1, 0, 0, 0]
    lower.theta0:  [1, -1, 0, 0, 0]
    upper.theta1s: [0,  0, 1, 0, 0]
    lower.theta1s: [0,  0, -1, 0, 0]
    upper.theta1c: [0,  0, 0, 1, 0]
    lower.theta1c: [0,  0, 0, 1, 0]
    prop.theta0:   [0,  0, 0, 0, 1]
output:
  blade_map_revs: 4               # 4 main revolutions = 17 propulsor revolutions (A.7)
trim:
  targets: [vehicle.CFx, vehicle.CFz, vehicle.CMx, vehicle.CMy, vehicle.CMz]
  target: [-0.00072, 0.012, 0, 0, 0]
