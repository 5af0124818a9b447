extends: [../validation/caradonna_tung_hover.yaml, ../abc/part_propulsor.yaml]
remove: [rotors.rotor, time]
quick:
  time.revolutions: 1
  rotors.propulsor.blades: 4
