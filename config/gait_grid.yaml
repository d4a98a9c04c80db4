# Command grids and floors of the simulated gaits (sim_bridge.gait_grid, command `sim_gait_grid`).
#
# A grid is every combination of its frequencies (Hz), amplitudes (swing scale, 1.0 = the mapping's nominal swing)
# and foot frictions, run for duration_s simulated seconds per cell with the default (or --mapping) mapping.
# `floors` are the per-gait pass marks of the table (issue 9, section 3); best_cell is the fastest cell whose
# footfall lags are within lag_tolerance_cycles, and for the walk also its mean duty factor.
grids:
  main:                          # the tuner's operating range
    frequencies_hz: [1.5, 2.0, 2.5]
    amplitudes: [0.8, 1.0, 1.2]
    frictions: [0.6, 0.9, 1.2]
    duration_s: 30.0
  unseen:                        # in between the main grid's values, longer runs: never seen by the tuning
    frequencies_hz: [1.75, 2.25]
    amplitudes: [0.9, 1.1]
    frictions: [0.75, 1.05]
    duration_s: 60.0
  dense:                         # the main grid with the frequencies halfway between its knots (cmd_vel
    frequencies_hz: [1.5, 1.75, 2.0, 2.25, 2.5]   # commands any frequency in the range): `sim_gait_grid --grid
    amplitudes: [0.8, 1.0, 1.2]                    # dense` checks them, `sim_touchdown_trim --grid dense` trims there
    frictions: [0.6, 0.9, 1.2]
    duration_s: 30.0
seed: 0                          # start-pose noise seed of every cell
floors:
  min_forward_speed_mps: 0.05    # in every cell
  lag_tolerance_cycles: 0.05     # a cell is "on its pattern" when every footfall lag is within this of the table
  min_cells_on_pattern: 0.90     # fraction of cells on their pattern
  max_tilt_rms_deg: 4.0          # roll and pitch RMS, every cell
  best_cell:                     # per gait: the fastest cell on its pattern must reach these
    walk: {min_speed_mps: 0.30, min_mean_duty: 0.55}
    trot: {min_speed_mps: 0.50}
    pace: {min_speed_mps: 0.30}
    bound: {min_speed_mps: 0.40}
switches:                        # sim_gait_grid --switches and the simulator switch test
  frequency_hz: 2.0
  cycles_per_gait: 2.0           # gait cycles between two switches
  # An Euler circuit of the 12 ordered switches between the four gaits (each pair in both directions once).
  sequence: [walk, trot, walk, pace, walk, bound, trot, pace, trot, bound, pace, bound, walk]
