# Configuration 3 of the reductionist study: main rotor, propulsor, fuselage and tailplane
# (reference study §2.3, table 2.2, table A.3; part_fuselage_tailplane.yaml has the bodies and
# their assumptions), trimmed as rotor_propulsor.yaml.
extends: [../abc/rotor_propulsor.yaml, ../abc/part_fuselage_tailplane.yaml]
name: abc_full
quick:
  blade.stations: 20
  rotors.prop.blade.stations: 12
  bodies.fuselage.panels_axial: 40
  bodies.fuselage.panels_around: 24
