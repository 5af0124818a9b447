# A prescribed wake that starts at another age than the blade's near lattice ends would lose (or
# double) the vorticity between them.
# expect: start_age_mismatch.yaml:6:18: error: wake.start_age_deg: start_age_deg = 0 but rotor 'rotor' has a blade model whose near wake ends at 30 deg
extends: ../validation/caradonna_tung_hover_prescribed.yaml
wake:
  start_age_deg: 0
