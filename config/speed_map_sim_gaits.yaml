# Speed map of mapping 'sim_gaits', measured in the simulator by:
#   sim_speed_map --mapping sim_gaits --gaits trot --update --out config/speed_map_sim_gaits.yaml
# on 2026-12-15 (8 s runs, 3 s warm-up, friction 0.9). GENERATED: do not edit, rerun the command.
# Per point of the gait's path (config/steering.yaml): speed_mps with the heading held (closed loop),
# yaw_gain_rad_s = yaw rate per unit turn differential (open loop, +-d runs: yaw_rates_rad_s),
# heading_held_deg = heading change over the judged window of the closed-loop run.
# Points that fell or could not turn the commanded way are left out. Each gait says which
# command measured it (measured_by; --update re-measures some gaits and keeps the others).
mapping: sim_gaits
gaits:
  trot:
    measured_by: sim_speed_map --mapping sim_gaits --gaits trot --update --out config/speed_map_sim_gaits.yaml on 2026-12-15
    path:
    - frequency_hz: 1.5
      stride: 0.6
      speed_mps: 0.0216
      yaw_gain_rad_s: 0.795
      heading_held_deg: 1.0
      yaw_rates_rad_s: [0.1973, -0.2002]
      fell: false
    - frequency_hz: 2.0
      stride: 0.6
      speed_mps: 0.1911
      yaw_gain_rad_s: 0.7676
      heading_held_deg: 2.3
      yaw_rates_rad_s: [0.1933, -0.1905]
      fell: false
    - frequency_hz: 2.0
      stride: 1.0
      speed_mps: 0.2125
      yaw_gain_rad_s: 1.0871
      heading_held_deg: 1.2
      yaw_rates_rad_s: [0.2691, -0.2744]
      fell: false
    - frequency_hz: 2.5
      stride: 1.0
      speed_mps: 0.236
      yaw_gain_rad_s: 2.1388
      heading_held_deg: -21.6
      yaw_rates_rad_s: [0.4333, -0.6361]
      fell: false
    - frequency_hz: 2.5
      stride: 1.25
      speed_mps: 0.3561
      yaw_gain_rad_s: 1.6612
      heading_held_deg: -22.9
      yaw_rates_rad_s: [0.2778, -0.5528]
      fell: false
    - frequency_hz: 3.0
      stride: 1.25
      speed_mps: 0.4523
      yaw_gain_rad_s: 0.9083
      heading_held_deg: -1.3
      yaw_rates_rad_s: [0.243, -0.2111]
      fell: false
  walk:
    measured_by: sim_speed_map --mapping sim_gaits --out config/speed_map_sim_gaits.yaml on 2026-12-15
    path:
    - frequency_hz: 2.0
      stride: 0.6
      speed_mps: 0.2165
      yaw_gain_rad_s: 0.9479
      heading_held_deg: 0.3
      yaw_rates_rad_s: [0.2447, -0.2292]
      fell: false
    - frequency_hz: 2.0
      stride: 0.9
      speed_mps: 0.3041
      yaw_gain_rad_s: 1.1578
      heading_held_deg: 1.3
      yaw_rates_rad_s: [0.2923, -0.2865]
      fell: false
