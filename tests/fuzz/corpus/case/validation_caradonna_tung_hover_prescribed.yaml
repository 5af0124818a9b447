# Caradonna & Tung (1981) hover, theta = 8 deg: Weissinger-L lifting line + prescribed tip-vortex wake
# (issue 5). Measured C_T = 0.00459 (shared/data/README.md §1.2), sectional C_L in
# shared/data/caradonna_tung_1981_sectional_CL_theta8.csv.
# The blade's near lattice (30 deg of wake age, open end) carries the near wake; the prescribed tip
# and root filaments start where it ends (wake.start_age_deg = blade.near_wake_deg), so that no
# vorticity is counted twice (docs/prescribed_wake.md). 5 and 12 deg: --set rotors.rotor.collective_deg=5.
extends: ../validation/caradonna_tung_hover_weissinger_l.yaml
remove: [wake.induced_power_factor]
name: caradonna_tung_hover_8deg_prescribed
wake:
  type: prescribed_wake
  hover_model: kocurek_tangler
  revolutions: 6
  start_age_deg: 30
  # C&T fig. 9: the measured tip vortex contracts to r/R = 0.878, not to the correlations' 0.78
  # (shared/data/README.md §1.4); the descent is Kocurek-Tangler's.
  contraction: 0.878
  # the near lattice's open trailed legs carry the inboard trailed vorticity for 30 deg; a
  # concentrated root vortex at r0 = 0.167R would over-predict the inboard downwash (docs).
  root_vortex: false
time:
  revolutions: 8
  steps_per_rev: 72
  average_revs: 1
quick:
  time.revolutions: 5
