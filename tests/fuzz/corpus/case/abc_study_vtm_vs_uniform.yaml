# The three ABC configurations under two wake models: momentum uniform inflow with blade-element
# strips (the case files as they are) and Weissinger-L blades in the VTM (study_vtm.yaml), each
# trimmed at μ = 0.15 — the comparison of the reference study's figure 4.11 extended to the
# propulsor and the full aircraft. Run:
#   rotorlab study configs/abc/study_vtm_vs_uniform.yaml -o out/abc_wakes
name: abc_vtm_vs_uniform_inflow
title: "ABC compound helicopter at μ = 0.15: uniform inflow vs VTM, three configurations"
variants:
  - {name: isolated_rotor_ui, label: "Isolated rotor, uniform inflow", case: isolated_rotor.yaml}
  - {name: isolated_rotor, label: "Isolated rotor, VTM", case: isolated_rotor_vtm.yaml}
  - {name: rotor_propulsor_ui, label: "Rotor + propulsor, uniform inflow", case: rotor_propulsor.yaml}
  - {name: rotor_propulsor, label: "Rotor + propulsor, VTM", case: rotor_propulsor_vtm.yaml}
  - {name: full_ui, label: "Full configuration, uniform inflow", case: full.yaml}
  - {name: full, label: "Full configuration, VTM", case: full_vtm.yaml}
differences:
  - [isolated_rotor_ui, isolated_rotor]
  - [rotor_propulsor_ui, rotor_propulsor]
  - [full_ui, full]
report: {main_rotor: [upper, lower], propulsor: prop, body: fuselage, propulsor_revolutions: 17, main_revolutions: 4}
