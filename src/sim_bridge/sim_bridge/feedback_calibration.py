"""Measure the J1 oscillator phase at which each foot lifts off, open loop: the psi of config/feedback.yaml.

    python -m sim_bridge.feedback_calibration --gaits walk trot --duration 20

Prints, per gait, the circular mean (cycles) of the J1 phase at every lift-off after the warm-up, per leg end
(front, hind) and per leg, with the resultant length (1 = the same phase at every lift-off).
"""
from __future__ import annotations

import argparse
from typing import Optional

import numpy as np

from cpg_core.mapping import load_mapping
from cpg_core.network import TWO_PI

from .metrics import circular_mean_cycles, debounce
from .physics import AiboSim
from .runner import make_controller, physics_steps_per_tick, runner_defaults


def liftoff_phases(gait: str, duration_s: float = 20.0, mapping: Optional[str] = None,
                   frequency_hz: float = 2.0) -> dict[str, tuple[float, float]]:
    """{leg or leg end: (circular mean J1 phase at lift-off in cycles, resultant length)}."""
    defaults = runner_defaults()
    rate = float(defaults["controller_rate_hz"])
    with AiboSim() as sim:
        prof = load_mapping(mapping or defaults["mapping"], sim.profile)
        ctrl = make_controller(gait, prof, sim.profile, frequency_hz=frequency_hz)
        substeps = physics_steps_per_tick(rate, sim.dt)
        dt = substeps * sim.dt
        live = ctrl.step(dt)
        sim.reset(positions=live.positions, seed=0)
        j1 = [ctrl.profile.index(ctrl.profile.joint(leg, "j1").name) for leg in ctrl.profile.legs]
        n = int(round(duration_s / dt))
        contacts, phases = np.empty((n, 4), dtype=bool), np.empty((n, 4))
        for k in range(n):
            sim.apply_targets(live.positions)
            sim.step(substeps)
            contacts[k] = sim.foot_contacts()[0]
            phases[k] = ctrl.network.theta[j1] / TWO_PI
            live = ctrl.step(dt)
    start = int(round(float(defaults["warmup_s"]) / dt))
    samples = max(2, int(round(float(defaults["contact_debounce_cycles"]) / frequency_hz / dt)))
    out: dict[str, tuple[float, float]] = {}
    ends: dict[str, list[float]] = {"front": [], "hind": []}
    for i, leg in enumerate(ctrl.profile.legs):
        c = debounce(contacts[start:, i], samples)
        lifts = np.flatnonzero(c[:-1] & ~c[1:]) + 1
        ph = phases[start:, i][lifts] % 1.0
        out[leg] = circular_mean_cycles(ph)
        ends["front" if ctrl.profile.is_front(leg) else "hind"].extend(ph.tolist())
    for end, values in ends.items():
        out[end] = circular_mean_cycles(np.array(values))
    return out


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gaits", nargs="+", default=["walk", "trot"])
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--mapping", default=None)
    ap.add_argument("--frequency", type=float, default=2.0)
    a = ap.parse_args(argv)
    for gait in a.gaits:
        res = liftoff_phases(gait, a.duration, a.mapping, a.frequency)
        print(gait, "  ".join(f"{k}: {m:.3f} (R {r:.2f})" for k, (m, r) in res.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
