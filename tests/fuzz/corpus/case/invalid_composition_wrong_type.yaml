# remove: and quick: of the wrong type had been ignored without a word.
# expect: composition_wrong_type.yaml:4:9: error: remove: expected a dotted path or a list of them
extends: ../validation/caradonna_tung_hover.yaml
remove: {rotors: rotor}
