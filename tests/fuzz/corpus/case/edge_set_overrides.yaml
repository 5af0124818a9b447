extends: ../validation/caradonna_tung_hover.yaml
#set rotors.rotor.blades=3
#set time={revolutions: 1, steps_per_rev: 8}
#set wake.type=prescribed
#set rotors.rotor.hub=[0, 0, 1e308]
#set name=
