# The isolated ABC coaxial rotor (isolated_rotor.yaml) with Weissinger-L blades and the Vorticity
# Transport Model wake (docs/vtm.md): the combination of the reference study (§2.6–2.7). Both rotors'
# blades shed into one VTM grid of nested levels, so each rotor feels the other's wake as well as
# its blades' near lattices. Trim as in the prescribed-wake case: the gain K there (uniform-inflow J⁺, τ ≈ 3 revs)
# and a start near the prescribed-wake trim, so no start-up finite-difference estimate is needed.
extends: isolated_rotor.yaml
remove: [blade.stations, wake.coaxial, quick]   # the base's quick sets blade.stations
name: abc_isolated_rotor_vtm
blade:
  type: weissinger_l
  panels: 12
  spacing: cosine
  near_wake_deg: 30
  near_wake_closure: closed
wake:
  type: vtm
  cells_per_radius: 10            # h = 0.55 m = 1.5 mean chords within 1.25R of each hub
  levels: 3                       # then 2h to 2.5R and 4h beyond (docs/vtm.md, nested levels)
  max_distance_radii: 12          # the far wake is kept on the coarse level to 12R (11 revs at μ = 0.15)
vehicle:
  initial_controls_deg: [4.86, -0.14, 0.05, 0.72]
trim:
  gain: [[2.964, -0.0099, 0.0169, 0.0286],
         [0.0, 1.802, -0.0075, -40.71],
         [0.0, 4.889, 0.0436, 16.80],
         [0.0125, 0.0438, -5.64, -0.0456]]
  average_revs: 2
  tolerance: 3.0e-5
time:
  revolutions: 32               # 7 min on 2 cores; the residual reached 5.2e-5 (docs/vtm.md)
  steps_per_rev: 68
  average_revs: 2
quick:
  time.revolutions: 4
