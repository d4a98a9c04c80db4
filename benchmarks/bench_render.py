"""What rendering the simulated robot costs (sim_bridge.render), next to the same simulation unrendered.

1. unrendered (baseline, same run): trot for S simulated seconds, LocomotionController at the runner's rate and the
   PyBullet ERS-7 at 1 kHz, a snapshot (trunk pose + joints) taken every 1/fps simulated seconds as the demo's
   recording has them: wall time and real-time factor.
2. rendered_inline: the same loop, also drawing each snapshot (RobotRenderer: TinyRenderer + floor + overlay), i.e.
   what capturing every Nth tick inside the physics loop would cost it: wall time, real-time factor, ms per frame.
3. files: the frames as an animated GIF and a contact sheet (write_gif / write_sheet): seconds and kB.
The demo renders after the run from its recording, so the simulation itself pays nothing; the rendering's own
time is frames x ms per frame + files. No goal: the issue asks for the cost to be measured.
Usage: python benchmarks/bench_render.py [--json PATH] [--quick]
"""
from __future__ import annotations

import os
import platform
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # the floor's small matrix products: no BLAS thread contention

from cpg_core.controller import LocomotionController  # noqa: E402
from sim_bridge.physics import AiboSim  # noqa: E402
from sim_bridge.render import RobotRenderer, Snapshot, render_settings, write_gif, write_sheet  # noqa: E402
from sim_bridge.runner import runner_defaults  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))   # run as a file or imported: the benchmarks' helpers
from results import bench_parser, write_json  # noqa: E402


def trot(seconds: float, fps: float, renderer: RobotRenderer | None) -> tuple[dict, list]:
    """Trot for `seconds` of simulated time; snapshot (and, with a renderer, draw) every 1/fps s."""
    runner = runner_defaults()
    rate = float(runner["controller_rate_hz"])
    ctrl = LocomotionController(gait="trot", mapping=runner["mapping"])
    frames: list = []
    with AiboSim() as sim:
        sim.reset()
        steps = max(1, round(1.0 / (rate * sim.dt)))
        every = max(1, round(rate / fps))
        start, cpu = time.perf_counter(), time.process_time()
        for k in range(int(seconds * rate)):
            sim.set_targets(ctrl.step(1.0 / rate).positions)
            sim.step(steps)
            if k % every == 0:
                position, orientation = sim.base_pose()
                snap = Snapshot(sim.sim_time, tuple(position), tuple(orientation), tuple(sim.joint_states()[0]))
                if renderer is not None:
                    renderer.show(snap)
                    frames.append(renderer.frame([f"trot  t = {snap.t:4.1f} s"]))
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return {"sim_s": seconds, "wall_s": wall, "cpu_s": cpu, "rtf": seconds / wall, "frames": len(frames)}, frames


def main(argv: list[str] | None = None) -> int:
    args = bench_parser(__doc__, "0.5 s of simulated time instead of 8 s (a smoke check)").parse_args(argv)
    settings = render_settings()
    film = settings["film"]
    fps, seconds = float(film["fps"]), 0.5 if args.quick else 8.0
    unrendered, _ = trot(seconds, fps, None)
    with RobotRenderer(settings) as renderer:
        rendered, frames = trot(seconds, fps, renderer)
    # The rendering's share of the rendered run (CPU time: less coloured by other processes than wall time).
    rendered["ms_per_frame"] = 1e3 * max(0.0, rendered["cpu_s"] - unrendered["cpu_s"]) / max(1, len(frames))
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        gif_kb = write_gif(frames, Path(tmp) / "film.gif", fps, int(film["gif_colours"])) / 1e3
        sheet_kb = write_sheet(frames[:int(film["sheet_stills"])], Path(tmp) / "sheet.png",
                               int(film["sheet_columns"])) / 1e3
        files_s = time.perf_counter() - start
    per_frame_ms = rendered["ms_per_frame"]
    result = {
        "benchmark": "render", "quick": args.quick, "python": platform.python_version(),
        "camera_px": [int(settings["camera"]["width_px"]), int(settings["camera"]["height_px"])], "fps": fps,
        "unrendered": unrendered, "rendered_inline": rendered,
        "files": {"seconds": files_s, "gif_kB": gif_kb, "sheet_kB": sheet_kb, "frames": len(frames)},
        "slowdown_inline": rendered["wall_s"] / unrendered["wall_s"],
        "render_s_per_sim_s": fps * per_frame_ms / 1e3 + files_s / seconds,
    }
    print(f"{'':34}{'sim s':>7}{'wall s':>8}{'real-time':>11}{'frames':>8}{'ms/frame':>10}")
    print(f"{'unrendered (baseline)':34}{seconds:>7.1f}{unrendered['wall_s']:>8.2f}{unrendered['rtf']:>10.2f}x"
          f"{'-':>8}{'-':>10}")
    print(f"{'rendered in the loop, ' + format(fps, 'g') + ' fps':34}{seconds:>7.1f}{rendered['wall_s']:>8.2f}"
          f"{rendered['rtf']:>10.2f}x{len(frames):>8}{per_frame_ms:>10.1f}")
    print(f"GIF + contact sheet: {files_s:.2f} s ({gif_kb:.0f} kB GIF of {len(frames)} frames, {sheet_kb:.0f} kB sheet)")
    print(f"in the loop: {result['slowdown_inline']:.2f}x the unrendered wall time; the demo renders after the run: "
          f"{result['render_s_per_sim_s']:.2f} s of rendering per simulated second filmed")
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
