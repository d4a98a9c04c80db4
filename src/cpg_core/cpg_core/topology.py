"""Network structures: the paper's 4-oscillator body network (Sec. II) and the 12-oscillator AIBO network (Fig. 9).

AIBO network: one oscillator per joint, in the robot profile's joint order (LF j1 j2 j3, RF ..., RH ..., LH ...).
The four J1 oscillators are the body oscillators: coupled all-to-all, they carry the gait. Each leg is a chain
J1 - J2 - J3, coupled both ways (paper) or one way (J1 drives J2 drives J3), strength from cpg_network.yaml.
Target pattern (phase of each oscillator relative to LF J1): psi = -2 pi lag(leg) + 2 pi lead_cycles(joint).
The network starts exactly on that pattern, so no convergence is needed at start-up.
"""
from __future__ import annotations

import numpy as np

from .errors import CpgConfigError
from .gaits import Gait
from .network import TWO_PI, OscillatorNetwork, pattern_offsets
from .network_config import AiboNetworkSpec, BodyNetworkSpec
from .profile import RobotProfile


def body_network(gait: Gait, spec: BodyNetworkSpec, *, method: str = "rk4", batch: int | None = None,
                 theta0: object = None) -> OscillatorNetwork:
    """The paper's body network on a gait (starts locked unless ``theta0`` is given)."""
    n = len(gait.lags)
    lam = np.full((n, n), spec.coupling)
    np.fill_diagonal(lam, 0.0)
    return OscillatorNetwork(spec.omega, lam, gait.phase_offsets, spec.amplitude, spec.mu, spec.damping,
                             method=method, batch=batch,
                             theta0=np.mod(gait.pattern, TWO_PI) if theta0 is None else theta0)


class AiboTopology:
    """Indices, parents and couplings of the 12-oscillator network for a robot profile."""

    def __init__(self, profile: RobotProfile, legs: tuple[str, ...]) -> None:
        if set(legs) != set(profile.legs):
            raise CpgConfigError("gait table legs", list(legs), f"the profile's legs {list(profile.legs)}")
        self.profile = profile
        self.names = profile.joint_names
        self.n = len(profile.joints)
        self.leg_of = tuple(j.leg for j in profile.joints)
        self.role_of = tuple(j.role for j in profile.joints)
        self.j1 = {leg: profile.index(profile.joint(leg, "j1").name) for leg in profile.legs}
        self.body = np.array([self.j1[leg] for leg in legs])   # in gait-table leg order
        self.root = int(self.body[0])
        parents = []
        for k, j in enumerate(profile.joints):
            parents.append(self.root if j.role == "j1" else self.j1[j.leg])
        self.parents = np.array(parents)

    def coupling(self, spec: AiboNetworkSpec) -> np.ndarray:
        """lambda_ij (row i receives from j)."""
        lam = np.zeros((self.n, self.n))
        for i in self.body:
            for j in self.body:
                if i != j:
                    lam[i, j] = spec.body_coupling
        for leg in self.profile.legs:
            chain = [self.profile.index(self.profile.joint(leg, r).name) for r in ("j1", "j2", "j3")]
            for up, down in zip(chain[:-1], chain[1:]):
                lam[down, up] = spec.leg_coupling
                if spec.leg_coupling_direction == "two_way":
                    lam[up, down] = spec.leg_coupling
        return lam

    def pattern(self, gait: Gait, lead_cycles: np.ndarray) -> np.ndarray:
        """Target phase of every oscillator relative to the root (LF J1), rad."""
        lag = np.array([gait.lag(leg) for leg in self.leg_of])
        return TWO_PI * (np.asarray(lead_cycles) - lag)


def aibo_network(topology: AiboTopology, spec: AiboNetworkSpec, omega: float, pattern: np.ndarray,
                 amplitude: float, *, method: str = "rk4") -> OscillatorNetwork:
    """The AIBO network started on ``pattern`` with r = R = amplitude * R_ref at rest."""
    R = amplitude * spec.amplitude_ref
    return OscillatorNetwork(omega, topology.coupling(spec), pattern_offsets(pattern), R, spec.mu, spec.damping,
                             method=method, theta0=np.mod(pattern, TWO_PI), r0=R, n=topology.n)
