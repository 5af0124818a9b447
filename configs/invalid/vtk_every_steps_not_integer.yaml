# A VTK snapshot interval that is not a whole number of steps.
# expect: vtk_every_steps_not_integer.yaml:5:20: error: output.vtk_every_steps: expected an integer, got '2.5'
extends: ../validation/caradonna_tung_hover.yaml
output:
  vtk_every_steps: 2.5
