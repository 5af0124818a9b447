# The isolated ABC coaxial rotor at μ = 0.15 (configs/abc/isolated_rotor_vtm.yaml: Weissinger-L
# blades, VTM wake) with its controls held at the values the VTM trim reached after 16 revolutions
# (controls_deg of that run), on a coarse grid, to compare the computed mean inflow with Glauert's
# momentum theory for the pair acting as one disk: λ = μ tan α_s + C_T/(2 √(μ² + λ²)), α_s the 4°
# forward shaft tilt (Leishman, Principles of Helicopter Aerodynamics, 2nd ed. 2006, eq. 2.127;
# the combined-disk model of coaxial rotors, §2.4 / Leishman & Syal 2008 for the coaxial case).
# Test: plugins/wake_vtm/abc_vtm_test.cpp. Results: docs/validation.md.
extends: ../abc/isolated_rotor_vtm.yaml
remove: [trim.targets, trim.target, trim.time_constant_revs, trim.tolerance, trim.perturbation_deg,
         trim.settle_revs, trim.measure_revs, trim.sensitivity, trim.average_revs]
name: abc_rotor_vtm_momentum
trim:
  type: fixed_controls
vehicle:
  initial_controls_deg: [7.268, -0.561, 0.815, 3.403]
wake:
  cells_per_radius: 8
time:
  revolutions: 4
  steps_per_rev: 36
  average_revs: 1
quick:
  time.revolutions: 3
