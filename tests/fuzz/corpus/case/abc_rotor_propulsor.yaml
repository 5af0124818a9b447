# Configuration 2 of the reductionist study: the coaxial main rotor plus the five-bladed pusher
# propulsor (reference study §2.4, tables 2.1–2.2 and A.2), trimmed in all five components
# (part_propulsor.yaml has the propulsor, its assumptions and the trim targets), blade-element
# strips with uniform inflow.
extends: [../abc/isolated_rotor.yaml, ../abc/part_propulsor.yaml]
name: abc_rotor_propulsor
rotors:
  prop:
    blade: {stations: 20}
quick:
  blade.stations: 20
  rotors.prop.blade.stations: 12
