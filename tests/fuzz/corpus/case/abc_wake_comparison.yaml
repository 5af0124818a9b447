# The same configuration (the isolated ABC coaxial rotor) under two wake models, each trimmed to
# the same mean thrust C_T = 0.012 and zero moments: uniform inflow (momentum theory) and the
# prescribed rigid skewed-helix wake — the comparison of the reference study's figure 4.11
# (VTM vs uniform inflow at the same average thrust). Run:
#   rotorlab study configs/abc/wake_comparison.yaml -o out/wakes --quick
name: abc_wake_comparison
title: "Isolated ABC coaxial rotor at μ = 0.15 and C_T = 0.012: uniform inflow vs prescribed wake"
variants:
  - {name: uniform_inflow, label: "Uniform inflow", case: isolated_rotor.yaml}
  - {name: prescribed_wake, label: "Prescribed wake", case: isolated_rotor_prescribed_wake.yaml}
differences:
  - [uniform_inflow, prescribed_wake]
report:
  main_rotor: [upper, lower]
