# The isolated ABC coaxial rotor (isolated_rotor.yaml) with the prescribed rigid skewed-helix wake
# (plugin wake_prescribed) instead of uniform inflow, trimmed to the same targets (C_W = 0.012,
# zero roll, pitch and yaw moments) — the second model of wake_comparison.yaml (figure 4.11).
# The trim gain K is given (not estimated): the blade-element rotor in a prescribed wake has
# close blade–vortex passages whose load spikes corrupt a start-up finite-difference estimate,
# so K is the uniform-inflow estimate J⁺ (logged by `rotorlab run configs/abc/isolated_rotor.yaml`)
# with τ = 3 revolutions, i.e. a third of the logged τ = 1 K. The run starts from the uniform-
# inflow trim (collective 5.9°). The blade-element loads in the prescribed wake are not periodic
# at this resolution (close vortex passages, revolution means scatter by ~1e-4), so the trim and
# the summary average 4 revolutions.
extends: ../abc/isolated_rotor.yaml
name: abc_isolated_rotor_prescribed_wake
wake:
  type: prescribed_wake
  revolutions: 2                  # wake age kept [rev]
blade:
  tip_loss: none                  # the wake carries the tip vortices (no Prandtl factor on top)
vehicle:
  initial_controls_deg: [4.86, -0.14, 0.05, 0.72]   # near its trim without tip loss (wake_comparison)
trim:
  # rows: collective_mean, collective_diff, theta1s, theta1c; columns: CFz, CMx, CMy, CMz [rad/rev]
  gain: [[2.964, -0.0099, 0.0169, 0.0286],
         [0.0, 1.802, -0.0075, -40.71],
         [0.0, 4.889, 0.0436, 16.80],
         [0.0125, 0.0438, -5.64, -0.0456]]
  average_revs: 4
  tolerance: 2.0e-5              # the acceptance bound: 4-rev means scatter by ~1e-5 here
time:
  revolutions: 40
  average_revs: 4
