# Configuration 2 (main rotor + propulsor, part_propulsor.yaml) with Weissinger-L blades on all
# three rotors and the VTM wake, as isolated_rotor_vtm.yaml. The propulsor sheds into the same grid:
# its finest level has h = R/40 = 0.1375 m (11.2 cells per propulsor radius, cells_per_rotor_radius
# 10), two levels below the main rotor's R/10. Blade sub-steps: 4 per wake step, so the propulsor
# (Ω_p = 4.25 Ω, 22.5° per step) advances 5.6° per sub-step and the main rotor 1.3°.
# Trim: the gain K of the prescribed-wake study (uniform-inflow J⁺ divided by 3, configs/abc/
# study.yaml) and a start where a 10-revolution quick run of this case ended (untrimmed).
extends: [../abc/isolated_rotor_vtm.yaml, ../abc/part_propulsor.yaml]
name: abc_rotor_propulsor_vtm
remove: [trim.sensitivity]       # the isolated rotor's 4-control J; here the 5-control K below
wake:
  cells_per_rotor_radius: 10
  levels: 5                       # R/40, R/20 about the propulsor; R/10, R/5, R/2.5 as the isolated rotor
vehicle:
  initial_controls_deg: [7.48, 0.01, 0.29, 3.05, 10.06]   # the end of a 10-revolution quick VTM run (not trimmed)
trim:
  gain: [[0.00423, 2.964, -0.009865, 0.0169, 0.02868], [0.09127, 0.003486, 1.802, -0.007516, -40.71],
         [0.2655, 0.009997, 4.889, 0.04348, 16.8], [-1.58, -0.04761, 0.04293, -5.639, -0.05698],
         [-20.87, -0.7933, -0.01171, 0.01089, -0.1504]]
time:
  substeps: 4
