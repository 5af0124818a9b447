# Caradonna & Tung (1981) hover, theta = 8 deg, with the Weissinger-L lifting line (issue 3) instead
# of strip theory, still with momentum (uniform) inflow. Measured C_T = 0.00459.
# The near lattice (30 deg of wake age, 6 rows of 5 deg) gives the tip loss; its end is left OPEN
# because uniform_inflow ignores released vorticity and the momentum inflow stands for the far
# wake (docs/weissinger_l.md, "Near wake with uniform inflow"). The tip loss being explicit, the
# induced-power factor of the strip-theory case is set back to kappa = 1.
extends: caradonna_tung_hover.yaml
remove: [blade.stations, fitted]   # κ = 1 here (no induced-power factor): nothing is fitted
name: caradonna_tung_hover_8deg_weissinger_l
blade:
  type: weissinger_l
  panels: 20
  spacing: cosine
  near_wake_deg: 30
  near_wake_closure: open
wake:
  induced_power_factor: 1.0
time:
  revolutions: 6
  steps_per_rev: 72
  average_revs: 1
