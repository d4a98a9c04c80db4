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
      speed_mps: 0.0031
      yaw_gain_rad_s: 0.795
      heading_held_deg: -3.4
      yaw_rates_rad_s: [0.1973, -0.2002]
      fell: false
    - frequency_hz: 2.0
      stride: 0.6
      speed_mps: 0.1767
      yaw_gain_rad_s: 0.8182
      heading_held_deg: -0.5
      yaw_rates_rad_s: [0.2052, -0.2039]
      fell: false
    - frequency_hz: 2.0
      stride: 1.0
      speed_mps: 0.2166
      yaw_gain_rad_s: 1.0324
      heading_held_deg: -2.1
      yaw_rates_rad_s: [0.2653, -0.2509]
      fell: false
    - frequency_hz: 2.5
      stride: 1.0
      speed_mps: 0.2823
      yaw_gain_rad_s: 0.7949
      heading_held_deg: -21.5
      yaw_rates_rad_s: [0.1115, -0.286]
      fell: false
    - frequency_hz: 2.5
      stride: 1.25
      speed_mps: 0.3667
      yaw_gain_rad_s: 0.6025
      heading_held_deg: -33.6
      yaw_rates_rad_s: [0.0624, -0.2388]
      fell: false
    - frequency_hz: 3.0
      stride: 1.25
      speed_mps: 0.4657
      yaw_gain_rad_s: 0.1725
      heading_held_deg: 5.0
      yaw_rates_rad_s: [0.1071, 0.0208]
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
