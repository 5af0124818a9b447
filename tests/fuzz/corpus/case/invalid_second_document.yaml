# A second YAML document had been ignored without a word.
# expect: second_document.yaml:5:1: error: a second YAML document
extends: ../validation/caradonna_tung_hover.yaml
---
name: ignored
