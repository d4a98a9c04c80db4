# Speed map of mapping 'sim_feet', measured in the simulator by:
#   sim_speed_map --mapping sim_feet --gaits walk --out config/speed_map_sim_feet.yaml --update
# on 2026-12-25 (8 s runs, 3 s warm-up, friction 0.9). GENERATED: do not edit, rerun the command.
# Per point of the gait's path (config/steering.yaml): speed_mps with the heading held (closed loop),
# yaw_gain_rad_s = yaw rate per unit turn differential (open loop, +-d runs: yaw_rates_rad_s),
# heading_held_deg = heading change over the judged window of the closed-loop run.
# Points that fell or could not turn the commanded way are left out. Each gait says which
# command measured it (measured_by; --update re-measures some gaits and keeps the others).
mapping: sim_feet
gaits:
  trot:
    measured_by: sim_speed_map --mapping sim_feet --gaits trot --out config/speed_map_sim_feet.yaml --update on 2026-12-25
    path:
    - frequency_hz: 1.5
      stride: 0.6
      speed_mps: 0.0878
      yaw_gain_rad_s: 1.006
      heading_held_deg: 0.7
      yaw_rates_rad_s: [0.2561, -0.2469]
      fell: false
    - frequency_hz: 2.0
      stride: 0.6
      speed_mps: 0.1024
      yaw_gain_rad_s: 1.7249
      heading_held_deg: -0.1
      yaw_rates_rad_s: [0.4312, -0.4313]
      fell: false
    - frequency_hz: 2.0
      stride: 1.0
      speed_mps: 0.1541
      yaw_gain_rad_s: 1.4837
      heading_held_deg: 0.0
      yaw_rates_rad_s: [0.3713, -0.3706]
      fell: false
    - frequency_hz: 2.5
      stride: 1.0
      speed_mps: 0.2709
      yaw_gain_rad_s: 2.9261
      heading_held_deg: -2.0
      yaw_rates_rad_s: [0.7269, -0.7361]
      fell: false
    - frequency_hz: 3.0
      stride: 1.0
      speed_mps: 0.4001
      yaw_gain_rad_s: 3.4166
      heading_held_deg: -0.9
      yaw_rates_rad_s: [0.8565, -0.8518]
      fell: false
    - frequency_hz: 3.0
      stride: 1.15
      speed_mps: 0.3843
      yaw_gain_rad_s: 2.576
      heading_held_deg: -7.4
      yaw_rates_rad_s: [0.6279, -0.6601]
      fell: false
  walk:
    measured_by: sim_speed_map --mapping sim_feet --gaits walk --out config/speed_map_sim_feet.yaml --update on 2026-12-25
    path:
    - frequency_hz: 1.2
      stride: 0.6
      speed_mps: 0.0498
      yaw_gain_rad_s: 0.6029
      heading_held_deg: -0.7
      yaw_rates_rad_s: [0.153, -0.1484]
      fell: false
    - frequency_hz: 1.5
      stride: 0.8
      speed_mps: 0.0828
      yaw_gain_rad_s: 0.7315
      heading_held_deg: -0.7
      yaw_rates_rad_s: [0.1812, -0.1845]
      fell: false
    - frequency_hz: 2.0
      stride: 0.8
      speed_mps: 0.1314
      yaw_gain_rad_s: 0.2321
      heading_held_deg: -5.7
      yaw_rates_rad_s: [0.076, -0.0401]
      fell: false
    - frequency_hz: 2.5
      stride: 1.0
      speed_mps: 0.1956
      yaw_gain_rad_s: 0.6137
      heading_held_deg: -5.2
      yaw_rates_rad_s: [0.1285, -0.1783]
      fell: false
    - frequency_hz: 3.0
      stride: 1.0
      speed_mps: 0.2539
      yaw_gain_rad_s: 1.8949
      heading_held_deg: -1.8
      yaw_rates_rad_s: [0.4946, -0.4529]
      fell: false
    - frequency_hz: 3.5
      stride: 1.0
      speed_mps: 0.2825
      yaw_gain_rad_s: 1.4825
      heading_held_deg: 3.5
      yaw_rates_rad_s: [0.3691, -0.3721]
      fell: false
