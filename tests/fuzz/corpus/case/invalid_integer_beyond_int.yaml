# Integers are checked against the range of their C++ type (int) and the schema, never cut to
# int; the step count is bounded (docs/configuration.md §Limits).
# expect: integer_beyond_int.yaml:10:13: error: rotors.rotor.blades: value 4294967298 is out of range: must be in [1, 64]
# expect: integer_beyond_int.yaml:12:13: error: time.substeps: value 2147483648 is out of range: must be <= 2147483647 (the range of int)
# expect: integer_beyond_int.yaml:13:16: error: time.revolutions: revolutions × steps_per_rev = 3.6e+19 wake steps, more than the limit of 10000000
extends: ../validation/caradonna_tung_hover.yaml
rotors:
  rotor:
    # 4294967298 mod 2^32 = 2 blades if cut to int
    blades: 4294967298
time:
  substeps: 2147483648
  revolutions: 1e18
