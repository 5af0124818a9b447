# Caradonna & Tung hover (blade_element, uniform inflow): thrust and power over 50 collectives from
# 0 to 12 deg. `rotorlab sweep configs/sweeps/caradonna_tung_collective.yaml -o out/ct_sweep -j 2`
# writes out/ct_sweep/sweep.csv and sweep.png (docs/sweeps.md).
name: caradonna_tung_collective
case: ../validation/caradonna_tung_hover.yaml
sweep:
  rotors.rotor.collective_deg: {from: 0, to: 12, count: 50}
set:
  time.revolutions: 4
plot:
  x: rotors.rotor.collective_deg
  y: [components.rotor.CT, components.rotor.CP]
