# The isolated ABC coaxial rotor (isolated_rotor.yaml) with Weissinger-L blades and the Vorticity
# Transport Model wake (docs/vtm.md): the combination of the reference study (§2.6–2.7). Both rotors'
# blades shed into one VTM grid of nested levels, so each rotor feels the other's wake as well as
# its blades' near lattices. Trim: K = J⁺/τ with J the VTM's sensitivity at the trim (finite
# differences, 34 steps per revolution, docs/vtm.md "Forward flight") and τ = 2 revolutions, from a
# start near the VTM trim. As shipped it trims to a residual of 2.2e-8 in 32 revolutions (99 s on
# one thread; docs/vtm.md).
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
  initial_controls_deg: [7.08, -0.618, 0.806, 3.259]
trim:
  sensitivity: [[0.1014, 0.01999, 0.01727, 0.036349], [-0.0091381, 0.00036732, 0.017647, -0.0041638],
                [0.0040924, -0.0032456, 0.0035083, -0.033234], [-0.0012068, -0.0084814, -0.001658, -0.0011958]]
  time_constant_revs: 2
  average_revs: 2
  tolerance: 2.0e-5              # the study's trim criterion
time:
  revolutions: 32               # 99 s on one thread with another run (docs/vtm.md)
  steps_per_rev: 68
  average_revs: 2
quick:
  time.revolutions: 4
