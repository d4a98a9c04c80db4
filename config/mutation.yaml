# What `make mutation` mutates and which tests must kill the mutants (scripts/mutation.py, cosmic-ray).
# Each target: the source files (mutated in place in src/, restored after every mutant) and the fast unit tests
# that cover them. A mutant that survives every test is listed in reports/mutation/<target>.md: a behaviour
# the suite does not pin down. timeout_s bounds one test run (a mutant that loops forever counts as killed).
targets:
  cpg_core_errors:
    modules: [src/cpg_core/cpg_core/errors.py]
    tests: [tests/cpg_core/test_validators.py]
    timeout_s: 60
  urbi_parser:
    modules: [src/aibo_bridge/aibo_bridge/urbi/parser.py]
    tests: [tests/aibo_bridge/test_urbi_parser.py]
    timeout_s: 60
  urbi_sensors:   # the robot's sensor lines (accelerometer, paw switches), the parser's events and errors
    modules: [src/aibo_bridge/aibo_bridge/urbi/sensors.py, src/aibo_bridge/aibo_bridge/urbi/events.py,
              src/aibo_bridge/aibo_bridge/urbi/errors.py]
    tests: [tests/aibo_bridge/test_sensors.py, tests/aibo_bridge/test_urbi_parser.py]
    timeout_s: 60
  urbi_encoder:
    modules: [src/aibo_bridge/aibo_bridge/urbi/encoder.py]
    tests: [tests/aibo_bridge/test_urbi_encoder.py]
    timeout_s: 60
  link_session:
    modules: [src/aibo_bridge/aibo_bridge/link_session.py]
    tests: [tests/aibo_bridge/test_link_session.py]
    timeout_s: 60
  joint_targets:
    modules: [src/cpg_node_kit/cpg_node_kit/joint_targets.py]
    tests: [tests/cpg_node_kit/test_joint_targets.py]
    timeout_s: 60
  polled_inputs:   # the sensor messages cpg_node's tick takes itself (real rclpy and DDS, in one process)
    modules: [src/cpg_node_kit/cpg_node_kit/polled_inputs.py]
    tests: [tests/cpg_node_kit/test_polled_inputs.py]
    timeout_s: 60
  cpg_core_network:
    modules: [src/cpg_core/cpg_core/network.py, src/cpg_core/cpg_core/transitions.py, src/cpg_core/cpg_core/gaits.py]
    tests: [tests/cpg_core/test_network.py, tests/cpg_core/test_transitions.py, tests/cpg_core/test_gaits.py]
    timeout_s: 300
  cpg_core_mapping:   # the output mapping and its schedules (1,100+ mutants)
    modules: [src/cpg_core/cpg_core/mapping.py]
    tests: [tests/cpg_core/test_mapping.py, tests/cpg_core/test_mapping_schedules.py, tests/cpg_core/test_controller.py]
    timeout_s: 120
  cpg_core_controller:   # the controller (1,200+ mutants); its foot-path and steering branches have their own tests
    modules: [src/cpg_core/cpg_core/controller.py]
    tests: [tests/cpg_core/test_controller.py, tests/cpg_core/test_steering.py, tests/cpg_core/test_foot_path.py]
    timeout_s: 300
  cpg_core_limits:   # the joint speed guarantee alone (a part of cpg_core_mapping small enough for one sitting)
    modules: [src/cpg_core/cpg_core/limits.py]
    tests: [tests/cpg_core/test_limits.py]
    timeout_s: 60
  cpg_core_auto_gait:   # `gait: auto`: which gait a speed command runs in
    modules: [src/cpg_core/cpg_core/auto_gait.py]
    tests: [tests/cpg_core/test_auto_gait.py]
    timeout_s: 60
  cpg_core_foot_path:
    modules: [src/cpg_core/cpg_core/foot_path.py]
    tests: [tests/cpg_core/test_foot_path.py]
    timeout_s: 300
  cpg_core_feedback:
    modules: [src/cpg_core/cpg_core/feedback.py]
    tests: [tests/cpg_core/test_feedback.py]
    timeout_s: 60
  cpg_core_kinematics:   # the legs' forward and inverse kinematics, both chains
    modules: [src/cpg_core/cpg_core/kinematics.py, src/cpg_core/cpg_core/abduction_chain.py]
    tests: [tests/cpg_core/test_kinematics.py, tests/cpg_core/test_abduction_chain.py]
    timeout_s: 120
  cpg_core_steering:   # cmd_vel's speed maps, the turn differential and the heading loop
    modules: [src/cpg_core/cpg_core/steering.py]
    tests: [tests/cpg_core/test_steering.py, tests/cpg_core/test_auto_gait.py]
    timeout_s: 120
  cpg_core_setup:   # what the networks are built from: config lookup, network settings, profiles, topology, integrators
    modules: [src/cpg_core/cpg_core/config.py, src/cpg_core/cpg_core/network_config.py, src/cpg_core/cpg_core/profile.py,
              src/cpg_core/cpg_core/topology.py, src/cpg_core/cpg_core/integrators.py, src/cpg_core/cpg_core/body.py]
    tests: [tests/cpg_core/test_topology.py, tests/cpg_core/test_network.py, tests/cpg_core/test_transitions.py,
            tests/cpg_core/test_mapping.py, tests/cpg_core/test_validators.py]
    timeout_s: 300
