"""The README's simulation results: a markdown table of the gait metrics and pictures (gait diagram + body path).

``sim_gait_metrics --report DIR`` writes DIR/table.md, DIR/metrics.json and DIR/gait_<mapping>_<gait>.png
(a footfall diagram from the simulated contacts over the last cycles, and the trunk path seen from above),
plus DIR/straightness.md: the tuned walk and trot over several foot friction values.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from cpg_core.errors import CpgConfigError
from cpg_core.mapping import load_mapping
from cpg_core.profile import load_robot_profile

from .metrics import GaitMetrics
from .metrics_table import metrics_table
from .runner import run_gait, runner_defaults


def plot_gait(m: GaitMetrics, path: str | Path, cycles: float = 4.0) -> None:
    """Footfall diagram (contacts of the last `cycles` cycles, legs LF RF RH LH) and the trunk path from above."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = m.series
    fig, (ax_g, ax_p) = plt.subplots(1, 2, figsize=(11, 3.4), gridspec_kw={"width_ratios": [1.6, 1]})
    ct, contacts = np.asarray(s["contact_t"]), np.asarray(s["contacts"])
    end = ct[-1]
    window = ct >= end - cycles / m.frequency_hz
    legs = list(m.footfall_lag)          # the profile's leg order
    for row, leg in enumerate(legs):
        c = contacts[window, row]
        t = ct[window]
        edges = np.flatnonzero(np.diff(np.r_[0, c.astype(np.int8), 0]))
        spans = [(t[a], t[min(b, len(t) - 1)] - t[a]) for a, b in zip(edges[::2], edges[1::2])]
        ax_g.broken_barh(spans, (row - 0.35, 0.7), color="0.2")
    ax_g.set_yticks(range(len(legs)), legs)
    ax_g.invert_yaxis()
    ax_g.set_xlabel("time (s)")
    lags = "  ".join(f"{leg} {m.footfall_lag[leg]:.2f} ({m.expected_lag[leg]:.2f})" for leg in legs[1:])
    ax_g.set_title(f"{m.gait}, mapping {m.mapping}: stance (dark); lag (table) {lags}", fontsize=9)
    xyz = np.asarray(s["xyz"])
    ax_p.plot(xyz[:, 0], xyz[:, 1], lw=1.2)
    ax_p.plot(xyz[0, 0], xyz[0, 1], "go", ms=4, label="start")
    ax_p.plot(xyz[-1, 0], xyz[-1, 1], "rs" if m.fell else "ko", ms=4, label="fall" if m.fell else "end")
    ax_p.set_aspect("equal", adjustable="datalim")
    ax_p.set_xlabel("x (m)")
    ax_p.set_ylabel("y (m)")
    ax_p.set_title(f"trunk path, {m.duration_s:.0f} s: v {m.forward_speed_mps:+.3f} m/s, "
                   f"yaw {m.heading_drift_deg:+.0f} deg", fontsize=9)
    ax_p.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _written_for(mapping: str, profile: str) -> bool:
    """Whether a mapping loads for this robot (the paper's is the ERS-7's)."""
    try:
        load_mapping(mapping, load_robot_profile(profile))
    except CpgConfigError:
        return False
    return True


def write_report(out_dir: str | Path, gaits: Sequence[str] = ("walk", "trot", "pace", "bound"),
                 mappings: Sequence[str] = ("paper", "sim_tuned"), duration_s: float | None = None,
                 seed: int = 0, profile: str = "aibo_ers7", frequency_hz: float | None = None) -> list[GaitMetrics]:
    """Run every gait with every mapping, write table.md, metrics.json, the PNGs and straightness.md."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    defaults = runner_defaults(profile=profile)
    if list(mappings) == [defaults["mapping"]] and _written_for("paper", profile):
        mappings = ["paper", defaults["mapping"]]   # the default next to eq. (4) as published, on its robot
    rows = []
    for mapping in mappings:
        for gait in gaits:
            m = run_gait(gait, duration_s, mapping=mapping, seed=seed, record_series=True, profile=profile,
                         frequency_hz=frequency_hz)
            print(f"# {gait} / {mapping}: {m.duration_s:.1f} s simulated in {m.wall_time_s:.1f} s",
                  file=sys.stderr, flush=True)
            plot_gait(m, out / f"gait_{mapping}_{gait}.png")
            rows.append(m)
    text = [f"# Simulated gaits (PyBullet {profile}, open loop, CPG at 200 Hz, physics 1 kHz)", "",
            f"{rows[0].duration_s:.0f} s per run, metrics after a {defaults['warmup_s']} s warm-up; lags are "
            "touchdown phases behind LF (cycles), duty factors per leg; fell = |roll| or |pitch| > 0.5 rad or "
            "trunk below half its standing height; CoT = sum|tau qdot| / (m g v).", "",
            metrics_table(rows, markdown=True), ""]
    (out / "table.md").write_text("\n".join(text), encoding="utf-8")
    straight = []
    for gait in ("walk", "trot"):
        if gait not in gaits:
            continue
        for mu in defaults["frictions"]:
            straight.append(run_gait(gait, duration_s, mapping=defaults["mapping"], seed=seed, friction=mu,
                                     profile=profile, frequency_hz=frequency_hz))
    if straight:
        (out / "straightness.md").write_text(
            "# Straightness over foot friction (tuned mapping)\n\n" + metrics_table(straight, markdown=True) + "\n",
            encoding="utf-8")
    (out / "metrics.json").write_text(json.dumps([m.to_dict() for m in rows + straight], indent=2),
                                      encoding="utf-8")
    print(metrics_table(rows))
    return rows
