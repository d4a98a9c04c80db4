# PyBullet physics and servo model of the simulated AIBO ERS-7 (sim_bridge.physics.AiboSim).
#
# One source of truth for the simulator's settings; sim_node and sim_gait_metrics read this file.
physics:
  timestep_s: 0.001             # 1 kHz physics
  gravity: 9.81                 # m/s^2
  # Constraint solver: sequential_impulse (PyBullet's default, iterative) or dantzig (a direct solve of the
  # contact/motor LCP each step, about 40 % cheaper per step while walking). Measured with dantzig: the pace falls
  # within 0.5 s and the paper-mapping walk within 3 s at mu 0.9 and 1.2 (both run 60 s with sequential_impulse),
  # and walk/trot need other front-leg leads; so the default stays sequential_impulse.
  constraint_solver: sequential_impulse
  solver_iterations: 30         # iterations of the sequential-impulse solver (also Dantzig's fallback)
  ground_friction: 1.0          # lateral friction of the ground; PyBullet multiplies it with the foot's
  foot_friction: 0.9            # lateral friction coefficient of the ball feet (effective mu = 0.9 x 1.0)
  foot_spinning_friction: 0.001 # torsional friction of a ball foot, m (keeps a point foot from spinning freely)
  foot_rolling_friction: 0.0
  restitution: 0.0
  contact_threshold_n: 0.05     # a foot counts as touching the floor above this normal force
servo:
  # Position servo with the ERS-7's speed limits: each physics step the motor drives the joint at
  # v = clip(bandwidth * (target - q), -max_velocity, +max_velocity) with at most torque_limit_nm of torque.
  # max_velocity per joint comes from the robot profile (J1 4.87 rad/s, J2 and knee 5.28 rad/s).
  bandwidth_per_s: 60.0         # P gain of the velocity loop, 1/s (a 17 ms time constant for small errors)
  torque_limit_nm: 1.0          # stall torque of a small hobby-class servo (about 10 kg cm)
  joint_damping: 0.002          # viscous joint friction, N m s/rad (URDF <dynamics damping>, set in PyBullet too)
reset:
  # Start pose in degrees per joint role, front and hind legs (hind is the mirror image through the profile's
  # sign convention, so the same numbers give the mirrored posture). Trunk at about 0.14 m.
  stand_pose_deg:
    front: {j1: 0.0, j2: 8.0, j3: 30.0}
    hind: {j1: 0.0, j2: 8.0, j3: 30.0}
  drop_clearance_m: 0.002       # the feet start this far above the ground
  settle_s: 0.5                 # hold the start pose this long before the clock starts
  noise_rad: 0.002              # with a seed: uniform noise added to the start joint angles (breaks symmetry)
fall:
  max_tilt_rad: 0.5             # |roll| or |pitch| above this is a fall
  min_height_fraction: 0.5      # trunk below this fraction of the settled height is a fall
runner:
  # sim_gait_metrics / sim_bridge.runner.run_gait: the CPG controller and the simulation in one process.
  controller_rate_hz: 200.0     # LocomotionController.step and set_targets rate (physics runs at 1/timestep_s)
  duration_s: 60.0              # simulated time per gait (the report command)
  warmup_s: 3.0                 # metrics ignore this start-up (except falls)
  contact_debounce_cycles: 0.1  # contact/flight runs shorter than this fraction of a cycle are chatter, not steps
  mapping: sim_feet             # default mapping profile of the runner and the tests (config/mapping_<name>.yaml)
  frictions: [0.6, 0.9, 1.2]    # foot friction values of the straightness check in the report
terrain:
  # The ground (sim_bridge.disturbances): flat | rough | slope. sim_node's terrain* parameters and the runner's
  # `terrain=` override these. rough: a PyBullet heightfield, heights uniform in [-height_m, +height_m] per
  # cell_m square, drawn from seed (the same seed, the same ground), spanning x in [-2, length_m - 2] and
  # y in [-width_m / 2, width_m / 2] (beyond it there is no ground). slope: a plane through the start point
  # inclined slope_deg about y (+ = uphill along +x, the start heading).
  kind: flat
  height_m: 0.01
  cell_m: 0.04
  length_m: 26.0
  width_m: 14.0
  seed: 0
  slope_deg: 0.0
