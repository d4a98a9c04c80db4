"""The gait metrics as a text or markdown table (sim_gait_metrics, the README report, the tuner)."""
from __future__ import annotations

from typing import Sequence

from .metrics import GaitMetrics

_COLUMNS = (("gait", "gait", "{}"), ("mapping", "mapping", "{}"), ("f Hz", "frequency_hz", "{:.2f}"),
            ("mu", "friction", "{:.2f}"), ("v m/s", "forward_speed_mps", "{:+.3f}"),
            ("lat m", "lateral_drift_m", "{:+.3f}"), ("yaw deg", "heading_drift_deg", "{:+.1f}"),
            ("roll rms", "roll_rms_rad", "{:.3f}"), ("pitch rms", "pitch_rms_rad", "{:.3f}"),
            ("fell", "fall_time_s", None), ("lags RF/RH/LH", "footfall_lag", None),
            ("max lag err", "max_lag_error", "{:.3f}"), ("duty LF/RF/RH/LH", "duty_factor", None),
            ("strides", "strides", "{}"), ("CoT", "cost_of_transport", "{:.2f}"))


def _cell(m: GaitMetrics, key: str, fmt: str | None) -> str:
    if key == "fall_time_s":
        return f"at {m.fall_time_s:.1f} s" if m.fell else "no"
    if key == "footfall_lag":
        return "/".join("-" if v != v else f"{v:.2f}" for v in (m.footfall_lag[leg] for leg in list(m.footfall_lag)[1:]))
    if key == "duty_factor":
        return "/".join(f"{m.duty_factor[leg]:.2f}" for leg in m.duty_factor)
    value = getattr(m, key)
    if isinstance(value, float) and value != value:
        return "-"
    return (fmt or "{}").format(value)


def metrics_table(rows: Sequence[GaitMetrics], markdown: bool = False) -> str:
    """The metrics as an aligned text table, or a markdown table."""
    header = [c[0] for c in _COLUMNS]
    cells = [[_cell(m, key, fmt) for _, key, fmt in _COLUMNS] for m in rows]
    if markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
        return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in cells])
    widths = [max(len(h), *(len(r[i]) for r in cells)) if cells else len(h) for i, h in enumerate(header)]
    fmt_row = "  ".join("{:>%d}" % w for w in widths).format
    return "\n".join([fmt_row(*header)] + [fmt_row(*r) for r in cells])
