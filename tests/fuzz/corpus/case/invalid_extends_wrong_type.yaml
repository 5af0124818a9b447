# extends: of the wrong type had been ignored without a word.
# expect: extends_wrong_type.yaml:3:10: error: extends: expected a file name or a list of them
extends: {file: ../validation/caradonna_tung_hover.yaml}
