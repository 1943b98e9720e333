# Capsize gallery 2, beam seas: the 70 m vessel with a small metacentric height (KG 6.6 m,
# GM 0.35 m) in steep regular beam waves near its roll resonance (H 6 m, T 11 s, steepness 1/32):
# the roll builds up over a few cycles until the hull goes over.
name: capsize-beam-seas
hull:
  sidecar: vessel_70m_5k.yaml     # from meshes/
  centre_of_gravity_m: [-0.3724602, 0.0, 6.6]
sea:
  spectrum: regular
  height_m: 6.0
  period_s: 11.0
  direction_deg: 90               # beam seas from starboard
wave_ramp_s: 11
ship:
  heading_deg: 0
radiation:
  method: estimate
duration_s: 90
time_step_s: 0.02
output_interval_s: 0.05
