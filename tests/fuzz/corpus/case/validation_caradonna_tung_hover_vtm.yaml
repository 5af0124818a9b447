# Caradonna & Tung (1981) hover, theta = 8 deg (measured C_T = 0.00459), with the Weissinger-L
# lifting line and the Vorticity Transport Model wake (docs/vtm.md). The blade's near lattice keeps
# 60 deg of wake age (with 30 deg C_T moved +5.7 % from h = R/16 to R/24, with 60 deg +1.6 %) and is
# CLOSED: older rows are released and deposited into the VTM cells, so
# every bit of shed and trailed vorticity is in exactly one place. No tip-loss factor (the wake
# resolves the tip vortices) and no induced-power factor (the induced velocity is computed).
extends: ../validation/caradonna_tung_hover.yaml
remove: [blade.stations, wake.induced_power_factor]
name: caradonna_tung_hover_8deg_vtm
blade:
  type: weissinger_l
  panels: 20
  spacing: cosine
  near_wake_deg: 60
  near_wake_closure: closed
wake:
  type: vtm
  cells_per_radius: 16
  max_distance_radii: 4
time:
  revolutions: 5
  steps_per_rev: 36
  substeps: 2
  average_revs: 1
quick:
  time.revolutions: 4             # at 3 the far wake is too young (C_T −8 %)
