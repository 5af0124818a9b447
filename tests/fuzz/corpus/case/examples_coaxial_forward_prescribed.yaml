# Coaxial rotor (Harrington rotor 2 geometry, configs/examples/coaxial_hover.yaml) in forward flight
# at advance ratio 0.15 with the prescribed wake (issue 5): every blade of both rotors trails a tip
# and a root vortex along a rigid skewed helix convected by the freestream plus the Glauert mean
# inflow of the pair's combined thrust (the undistorted wake of the reference study §4.1,
# figs. 4.1-4.2). Filaments: vtk/wake.pvd (ParaView, both rotors) and wake/tip_vortex_paths.csv
# (x-y plot: tools/plot_prescribed_wake.py).
extends: ../examples/coaxial_hover.yaml
name: coaxial_forward_prescribed_mu015
flight:
  advance_ratio: 0.15
wake:
  type: prescribed_wake
  revolutions: 3
  start_age_deg: 0        # blade_element sheds nothing: the filaments start at the blade
  resolution_deg: 10
remove: [wake.coaxial, wake.induced_power_factor]
blade:
  tip_loss: none          # the wake carries the tip vortices (Prandtl's factor would count them twice)
time:
  revolutions: 16
  steps_per_rev: 36
  average_revs: 1
quick:
  time.revolutions: 4
