"""The README's push picture: trunk roll, height and the footfall diagram through a lateral push, open loop beside
sensory feedback (same gait, same push, same start).

    python -m sim_bridge.feedback_figure --gait trot --impulse 1.2 --at 2.3 --out docs/images/feedback_push_trot.png
"""
from __future__ import annotations

import argparse
from typing import Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .feedback_loop import Push  # noqa: E402
from .runner import run_gait  # noqa: E402

PUSH_S = 0.1


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gait", default="trot")
    ap.add_argument("--impulse", type=float, default=1.2, help="N s, lateral (+y, to the left), over 0.1 s")
    ap.add_argument("--at", type=float, default=2.3, help="push time, s")
    ap.add_argument("--after", type=float, default=2.0, help="s shown after the push")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    push = [Push(a.at, (0.0, a.impulse / PUSH_S, 0.0), PUSH_S)]
    runs = {label: run_gait(a.gait, a.at + a.after, frequency_hz=2.0, feedback=fb, pushes=push, warmup_s=1.0,
                            record_series=True)
            for label, fb in (("open loop", None), ("feedback", "feedback.yaml"))}
    fig, axes = plt.subplots(4, 1, figsize=(8, 7.5), sharex=True,
                             gridspec_kw={"height_ratios": [2, 1.3, 1, 1]})
    colours = {"open loop": "tab:red", "feedback": "tab:blue"}
    for label, m in runs.items():
        s = m.series
        t = np.asarray(s["t"])
        axes[0].plot(t, np.degrees(s["roll"]), color=colours[label], label=f"{label}{' (fell)' if m.fell else ''}")
        axes[1].plot(t, np.asarray(s["xyz"])[:, 2] * 100, color=colours[label])
    axes[0].axhline(np.degrees(-0.5), color="grey", lw=0.8, ls=":")
    axes[0].axhline(np.degrees(0.5), color="grey", lw=0.8, ls=":")
    for ax in axes[:2]:
        ax.axvspan(a.at, a.at + PUSH_S, color="orange", alpha=0.3)
    axes[0].set_ylabel("roll, deg")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[0].set_title(f"{a.gait} at 2 Hz: {a.impulse:g} N s to the left over 0.1 s (orange); dotted: fall at 0.5 rad",
                      fontsize=9)
    axes[1].set_ylabel("height, cm")
    for ax, (label, m) in zip(axes[2:], runs.items()):
        s = m.series
        t, c = np.asarray(s["contact_t"]), np.asarray(s["contacts"], dtype=bool)
        for leg in range(c.shape[1]):
            on = np.flatnonzero(np.diff(np.r_[0, c[:, leg].astype(int), 0]))
            spans = [(t[i], t[min(j, len(t) - 1)] - t[i]) for i, j in zip(on[::2], on[1::2])]
            ax.broken_barh(spans, (leg + 0.1, 0.8), color=colours[label])
        ax.set_yticks(np.arange(c.shape[1]) + 0.5, ["LF", "RF", "RH", "LH"], fontsize=8)
        ax.set_ylabel(f"{label}\nfeet down", fontsize=8)
        ax.axvspan(a.at, a.at + PUSH_S, color="orange", alpha=0.3)
    axes[-1].set_xlabel("simulated time, s")
    axes[-1].set_xlim(a.at - 1.0, a.at + a.after)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print(f"wrote {a.out}: " + ", ".join(f"{k} fell={m.fell}" for k, m in runs.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
