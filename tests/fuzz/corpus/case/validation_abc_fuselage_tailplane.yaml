# Generic ABC-type compound fuselage with NACA 0012 tailplane (reference study table 2.2),
# body alone in the μ = 0.15 freestream of the study's main rotor (R = 5.5 m; ΩR assumed
# 200 m/s here, so V∞ = 30 m/s). ℓ = 2.04 R, nose at (−0.3825ℓ, 0, −0.1930ℓ) from the lower hub.
# Change tailplane_incidence_deg to see the tailplane lift change sign.
name: abc_fuselage_tailplane
flight:
  density: 1.225
  speed: 30
reference:
  radius: 5.5
  tip_speed: 200
time:
  steps: 2
  dt: 0.01
bodies:
  fuselage:
    type: vortex_panels
    geometry: abc_fuselage
    tailplane: true
    tailplane_incidence_deg: 0
    panels_axial: 64
    panels_around: 40
    panels_chordwise: 12
    panels_spanwise: 10
