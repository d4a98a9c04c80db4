"""The demo's films of the simulated robot: per segment an animated GIF and a contact sheet (sim_bridge.render).

Frames are drawn from the run's recording (measured joint_states and odom, 200 Hz), posed on a kinematic copy of
the model at config/render.yaml's frame rate of simulated time: the simulation never waits for the renderer, and
`demo.py --from-recording --render` redraws the films. Gait, frequency, command and time are overlaid.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from demo_recorder import Recording
from demo_report import auto_gait, segments


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in text).strip("_")


def render_films(rec: Recording, out: Path, profile: str | None = None,
                 settle_s: float = 0.0) -> list[dict[str, Any]]:
    """Write out/render/<k>_<command>.gif and .png per segment; one row per segment (paths, frames, sizes)."""
    from sim_bridge.render import RobotRenderer, film_times, render_settings, snapshots_at, write_gif, write_sheet
    from cpg_node_kit.parameters import load_defaults
    a = rec.arrays()
    if a["odom_t"].size < 2 or a["state_t"].size < 2:
        return []
    settings = render_settings()
    film = settings["film"]
    segs = segments(rec, float(a["odom_t"][-1]), settle_s, auto_gait())
    t0 = segs[0].start if segs else 0.0
    rows = []
    start = time.perf_counter()
    sim_params = load_defaults("sim_node.yaml", "sim_node")[0]   # the robot sim_node simulated (its own file)
    with RobotRenderer(settings, profile or sim_params["profile"], sim_params["physics_config"]) as renderer:
        columns = [rec.joint_names.index(n) for n in renderer.sim.joint_names]
        state_q = a["state_q"][:, columns]

        def draw(times: np.ndarray, seg) -> list:
            frames = []
            for snap in snapshots_at(times, a["state_t"], state_q, a["odom_t"], a["odom_xyz"], a["odom_quat"]):
                renderer.show(snap)
                frames.append(renderer.frame([f"{seg.gait}  {seg.frequency_hz:.2f} Hz", seg.command,
                                              f"t = {snap.t - t0:5.1f} s"]))
            return frames
        for k, seg in enumerate(segs):
            times = film_times(seg.start, seg.end, float(film["fps"]), float(film["seconds"]))
            if times.size == 0:
                continue
            cycle = 1.0 / seg.frequency_hz
            stills_t = max(seg.start, seg.end - cycle) + cycle * np.arange(int(film["sheet_stills"])) / int(
                film["sheet_stills"])
            stem = out / "render" / f"{k}_{_slug(seg.command)}"
            gif_bytes = write_gif(draw(times, seg), stem.with_suffix(".gif"), float(film["fps"]),
                                  int(film["gif_colours"]))
            png_bytes = write_sheet(draw(stills_t, seg), stem.with_suffix(".png"), int(film["sheet_columns"]))
            rows.append({"segment": seg.command, "gait": seg.gait, "gif": str(stem.with_suffix(".gif")),
                         "sheet": str(stem.with_suffix(".png")), "frames": int(times.size),
                         "gif_kB": gif_bytes / 1e3, "sheet_kB": png_bytes / 1e3})
    elapsed = time.perf_counter() - start
    frames = sum(r["frames"] for r in rows)
    md = ["", "## Films of the simulated robot", ""] + [
        f"- {r['segment']}: ![{r['segment']}](render/{Path(r['gif']).name}) "
        f"[one gait cycle]({'render/' + Path(r['sheet']).name})" for r in rows]
    with open(out / "summary.md", "a", encoding="utf-8") as f:
        f.write("\n".join(md) + "\n")
    print(f"Rendered {len(rows)} films ({frames} frames, {elapsed:.1f} s) in {out / 'render'}/")
    return rows
