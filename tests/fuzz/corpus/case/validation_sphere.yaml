# Sphere in a uniform stream, no rotor (issue 6 acceptance): the vortex-ring panel body must give
# C_p = 1 − 9/4 sin²θ (potential flow; shared/data/README.md §5.3) with max error ≤ 0.02 on
# 40 × 48 = 1920 panels. Output: sphere_centreline.csv (x/ℓ, mean C'_p, RMS C'_p, C_p on V∞) and
# sphere_surface.csv and vtk/body_sphere.pvd. The reference block only sets the C'_p basis (ΩR = 200 m/s).
name: sphere_potential_flow
flight:
  density: 1.225
  speed: 20
reference:
  radius: 1.0
  tip_speed: 200
time:
  steps: 2
  dt: 0.01
bodies:
  sphere:
    type: vortex_panels
    geometry: sphere
    radius: 0.5
    panels_axial: 40
    panels_around: 48
