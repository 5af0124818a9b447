# Configuration 3 (main rotor, propulsor, fuselage and tailplane; part_fuselage_tailplane.yaml)
# in the VTM, as rotor_propulsor_vtm.yaml. The bodies' vortex rings are part of the velocity that
# carries the cells; the tailplane's Kutta-edge wake is released into the grid; vorticity that the
# transport carries into the fuselage or the tailplane is removed and counted (docs/vtm.md).
# Trim: the gain K of the prescribed-wake study's full configuration and a start where a
# 10-revolution quick run of this case ended (untrimmed).
extends: [../abc/rotor_propulsor_vtm.yaml, ../abc/part_fuselage_tailplane.yaml]
name: abc_full_vtm
vehicle:
  initial_controls_deg: [7.45, 0.15, 0.12, 3.41, 9.08]   # the end of a 10-revolution quick VTM run (not trimmed)
trim:
  gain: [[0.01552, 2.934, 0.02999, 0.01017, -0.4343], [-0.05412, 0.01625, 1.769, -0.02973, -40.57],
         [0.3308, 0.007151, 4.924, 0.04844, 16.85], [-1.553, -0.05699, 0.05458, -5.635, -0.2735],
         [-20.84, -0.9035, 0.104, -0.01421, -1.52]]
bodies:
  fuselage:
    average_start: 3.13           # s: C'_p statistics from revolution 18 (the last 6 of 24, 14 of 32)
quick:
  bodies.fuselage.average_start: 1.3913   # s: the last 2 of the 10 revolutions of study_vtm.yaml's quick
