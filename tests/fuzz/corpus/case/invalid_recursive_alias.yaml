# An alias inside the node it names nests without end (it had overflowed the stack).
# expect: recursive_alias.yaml:4:14: error: YAML nesting deeper than 64 levels
extends: ../validation/caradonna_tung_hover.yaml
description: &a [*a]
