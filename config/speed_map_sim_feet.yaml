# Speed map of mapping 'sim_feet', measured in the simulator by:
#   sim_speed_map --mapping sim_feet --gaits trot --out config/speed_map_sim_feet.yaml
# on 2026-12-24 (8 s runs, 3 s warm-up, friction 0.9). GENERATED: do not edit, rerun the command.
# Per point of the gait's path (config/steering.yaml): speed_mps with the heading held (closed loop),
# yaw_gain_rad_s = yaw rate per unit turn differential (open loop, +-d runs: yaw_rates_rad_s),
# heading_held_deg = heading change over the judged window of the closed-loop run.
# Points that fell or could not turn the commanded way are left out. Each gait says which
# command measured it (measured_by; --update re-measures some gaits and keeps the others).
mapping: sim_feet
gaits:
  trot:
    measured_by: sim_speed_map --mapping sim_feet --gaits trot --out config/speed_map_sim_feet.yaml on 2026-12-24
    path:
    - frequency_hz: 1.5
      stride: 0.6
      speed_mps: 0.0714
      yaw_gain_rad_s: 0.1163
      heading_held_deg: 0.8
      yaw_rates_rad_s: [0.0249, -0.0333]
      fell: false
    - frequency_hz: 2.0
      stride: 0.6
      speed_mps: 0.1018
      yaw_gain_rad_s: 0.8205
      heading_held_deg: -0.3
      yaw_rates_rad_s: [0.2045, -0.2058]
      fell: false
    - frequency_hz: 2.0
      stride: 1.0
      speed_mps: 0.1549
      yaw_gain_rad_s: 0.3275
      heading_held_deg: 0.0
      yaw_rates_rad_s: [0.0834, -0.0803]
      fell: false
    - frequency_hz: 2.5
      stride: 1.0
      speed_mps: 0.189
      yaw_gain_rad_s: 0.4436
      heading_held_deg: 0.5
      yaw_rates_rad_s: [0.1188, -0.103]
      fell: false
    - frequency_hz: 2.5
      stride: 1.25
      speed_mps: 0.2236
      yaw_gain_rad_s: 0.3719
      heading_held_deg: -1.1
      yaw_rates_rad_s: [0.0991, -0.0869]
      fell: false
    - frequency_hz: 3.0
      stride: 1.25
      speed_mps: 0.2397
      yaw_gain_rad_s: 0.3675
      heading_held_deg: 0.5
      yaw_rates_rad_s: [0.0879, -0.0959]
      fell: false
