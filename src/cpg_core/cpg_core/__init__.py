"""Coupled amplitude-controlled phase oscillator (CPG) network for quadruped gaits: gaits, transitions, joint
mapping. Pure Python: numpy and PyYAML only (the offline tools are in cpg_tools)."""
from .body import BodyGaitNetwork
from .config import find_config, load_yaml
from .controller import ControllerState, JointTargets, LocomotionController
from .errors import CpgConfigError, finite, integer
from .gaits import Gait, GaitTable, gait_table_from_dict, load_gait_table
from .integrators import EULER, METHODS, MIDPOINT, RK4, ButcherTableau, RungeKuttaStepper
from .mapping import MappingProfile, ResolvedMapping, load_mapping, map_outputs, mapping_from_dict
from .network import TWO_PI, OscillatorNetwork, pattern_error, pattern_offsets, wrap_pi
from .network_config import NetworkConfig, load_network_config, network_config_from_dict
from .profile import Joint, RobotProfile, UrbiDevice, load_robot_profile
from .topology import AiboTopology, aibo_network, body_network
from .transitions import PatternScheduler, PatternTransition, TransitionSettings

__all__ = [
    "AiboTopology", "BodyGaitNetwork", "ButcherTableau", "ControllerState", "CpgConfigError", "EULER", "Gait",
    "GaitTable", "Joint", "JointTargets", "LocomotionController", "METHODS", "MIDPOINT", "MappingProfile",
    "NetworkConfig", "OscillatorNetwork", "PatternScheduler", "PatternTransition", "RK4", "ResolvedMapping",
    "RobotProfile", "RungeKuttaStepper", "TWO_PI", "TransitionSettings", "UrbiDevice", "aibo_network", "body_network",
    "find_config", "finite", "gait_table_from_dict", "integer", "load_gait_table", "load_mapping",
    "load_network_config", "load_robot_profile", "load_yaml", "map_outputs", "mapping_from_dict",
    "network_config_from_dict", "pattern_error", "pattern_offsets", "wrap_pi",
]
