# ROBIN fuselage alone at the Mineck & Gorton (2000) test speed (shared/data/README.md §3.2):
# U∞ = 27.24 m/s, ΩR = 209.46 × 0.86 m/s; body length 2l = 2 × 0.9857 m (l = 0.9857 m, so the
# rotor radius is 0.8725 l). Corrected Stock & Hillier (2021) coefficients, pylon included.
# Writes robin_centreline.csv (x/ℓ, x/(ℓ/2), mean, RMS and last C'_p, mean and last C_p) and
# vtk/body_robin.pvd.
name: robin_fuselage_alone
flight:
  density: 1.225
  speed: 27.24
reference:
  radius: 0.86
  tip_speed: 180.14
time:
  steps: 2
  dt: 0.001
bodies:
  robin:
    type: vortex_panels
    geometry: robin
    length: 1.9714
    pylon: true
    panels_axial: 64
    panels_around: 40
