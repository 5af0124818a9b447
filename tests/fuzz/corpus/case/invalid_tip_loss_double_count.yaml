# Prandtl tip loss on top of a wake that carries the tip vortices counts them twice.
# expect: tip_loss_double_count.yaml:6:13: error: blade.tip_loss: prandtl would count the tip vortices twice: the wake model already carries them
# expect: hint: use tip_loss: none with wakes that resolve tip vortices (prescribed_wake, vtm)
extends: ../examples/coaxial_forward_prescribed.yaml
blade:
  tip_loss: prandtl
