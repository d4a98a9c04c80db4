"""The paper's body network as an object (Sec. II, Figs. 3-6): four oscillators, gait switches, perturbation.

The same parts as the controller (OscillatorNetwork + PatternScheduler), without the joints: for the paper's
figures and the network-level tests.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

from .errors import integer
from .gaits import GaitTable, load_gait_table
from .network import check_dt
from .network_config import NetworkConfig, load_network_config
from .topology import body_network
from .transitions import PatternScheduler, TransitionSettings


class BodyGaitNetwork:
    """Body network on a gait; ``batch`` copies share the parameters. Parameters from cpg_network.yaml."""

    def __init__(self, gaits: GaitTable | str | os.PathLike = "gaits.yaml",
                 network: NetworkConfig | str | os.PathLike = "cpg_network.yaml", gait: str = "walk", *,
                 batch: int | None = None, theta0: Any = None, method: str | None = None,
                 transition: TransitionSettings | None = None) -> None:
        self.gait_table = load_gait_table(gaits)
        self.config = load_network_config(network)
        g = self.gait_table.get(gait)
        self.network = body_network(g, self.config.body, method=method or self.config.method, batch=batch,
                                    theta0=theta0)
        n = self.network.n
        self.scheduler = PatternScheduler(self.network, [0] * n, g.pattern, transition or self.config.transition)
        self.gait = g.name
        self._hold_remaining = 0.0

    @property
    def t(self) -> float:
        return self.network.t

    def set_gait(self, gait: str, start: Any = None) -> None:
        """Switch to ``gait`` along the moving set point (see cpg_core.transitions)."""
        g = self.gait_table.get(gait)
        self.gait = g.name
        self.scheduler.switch(g.pattern, start)

    def perturb(self, index: int, duration_s: float) -> None:
        """Hold oscillator ``index`` for ``duration_s`` seconds (paper Fig. 5)."""
        n = self.network.n
        index = integer("oscillator index", index, 0, n - 1)
        mask = np.zeros(n, dtype=bool)
        mask[index] = True
        self.network.hold(mask)
        self._hold_remaining = check_dt(duration_s)

    def step(self, dt: float) -> None:
        """Advance by one step of dt seconds (not validated: the inner loop of experiments)."""
        self.scheduler.advance(dt)
        self.network.step(dt)
        if self._hold_remaining > 0.0:
            self._hold_remaining -= dt
            if self._hold_remaining <= 1e-12:
                self._hold_remaining = 0.0
                self.network.hold(np.zeros(self.network.n, dtype=bool))

    def error(self) -> Any:
        """Worst pairwise phase error to the current gait's pattern (float, or (B,) for a batch)."""
        return self.scheduler.error()

    @property
    def in_progress(self) -> bool:
        return self.scheduler.in_progress()
