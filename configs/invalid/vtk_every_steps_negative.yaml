# A negative VTK snapshot interval.
# expect: vtk_every_steps_negative.yaml:5:20: error: output.vtk_every_steps: value -5 is out of range: must be >= 0
extends: ../validation/caradonna_tung_hover.yaml
output:
  vtk_every_steps: -5
