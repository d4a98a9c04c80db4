"""Benchmark steering (issue 10): cmd_vel speed tracking, heading hold, turning, a square, teleop loss, gait switches.

Every closed-loop row has its open-loop run beside it (same command, no heading feedback).
1. Straight at friction 0.6 / 0.9 / 1.2, walk and trot (sans-ROS runner, sim_bridge.drive, true yaw as
   feedback): heading and lateral drift over 10 s after a 3 s start. Goal: < 5 deg and < 0.3 m per 10 s.
   Heading drift = mean heading over the last gait cycle - over the first (the trunk yaws +-5 deg within every
   stride; the end-to-end sample difference is in the JSON too).
2. Through ROS (cpg_node + sim_node as separate processes on simulated time at 0.5x real time, Twist at 10 Hz
   from this process, imu feedback; the open-loop rows, feedback:=none, for the walk):
   - speed tracking: 0.10 / 0.20 / 0.30 m/s walk, trot up to 0.45 m/s, 20 s judged after 3 s. Goal +-15 %;
   - turning: angular.z +-0.3 rad/s at 0.1 and at 0.2 m/s (the square's and the straight rows' speed; the
     walk's slowest is 0.22 m/s, so its 0.1 m/s command saturates there) in walk and trot, 8 s judged. Goal
     within +-25 %, sign right;
   - square: 4 x (1.5 m at 0.2 m/s, 90 deg left at 0.3 rad/s), closed within 0.3 m of the start;
   - teleop loss: the stream stops; time to the stance (J1 amplitude < 10 %). Goal <= cmd_vel_timeout_s + 1 cycle;
   - gait switches walk -> trot -> walk while driving 0.2 m/s straight: heading change (cycle means, as the
     straight rows; the end-to-end sample difference and the largest deviation are in the JSON). Goal < 10 deg.
   - gait auto (closed loop, from the walk): 0.10 -> 0.35 -> 0.10 m/s, the speed picking the gait; speed over
     each step's last 5 s (goal +-15 %) and the heading change over the whole run (goal < 10 deg).
Usage: python benchmarks/bench_steering.py [--json PATH] [--quick]   (--quick: shorter runs, fewer rows)
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "scripts"), str(ROOT / "benchmarks")]   # the rig; the benchmarks' helpers

from cmd_vel_rig import heading_change, planar  # noqa: E402
from results import bench_parser, write_json  # noqa: E402

from cpg_core.config import find_config, load_node_parameters  # noqa: E402
from cpg_core.steering import load_speed_map, load_steering_config  # noqa: E402
from sim_bridge.drive import Drive  # noqa: E402
from sim_bridge.physics import AiboSim  # noqa: E402
from sim_bridge.runner import run_gait  # noqa: E402

MAPPING = str(load_node_parameters(find_config("cpg_node.yaml"), "cpg_node")["mapping"])   # the shipped default
GOALS = {"straight_heading_deg": 5.0, "straight_lateral_m": 0.3, "tracking_rel": 0.15, "yaw_rel": 0.25,
         "square_close_m": 0.3, "gait_switch_heading_deg": 10.0}
CYCLE_S = 0.5   # one gait cycle at the base 2 Hz
TURN_SPEEDS_MPS = (0.1, 0.2)   # forward speeds of the turning rows


def straight_sweep(duration_s: float, frictions: list[float], gaits: list[str], speed: float,
                   mapping: str = MAPPING) -> list[dict]:
    rows = []
    for gait in gaits:
        for mu in frictions:
            with AiboSim(friction=mu) as sim:
                for closed in (False, True):
                    m = run_gait(gait, 3.0 + duration_s, mapping=mapping, sim=sim, friction=mu, record_series=True,
                                 drive=Drive(lambda t: (speed, 0.0), closed_loop=closed))
                    per10 = 10.0 / m.window_s
                    t, yaw = m.series["t"], np.unwrap(m.series["yaw"])
                    judged = t >= 3.0
                    heading = math.degrees(heading_change(t[judged], yaw[judged]))   # cycle means, see cmd_vel_rig
                    rows.append({"gait": gait, "friction": mu, "loop": "closed" if closed else "open",
                                 "speed_mps": m.forward_speed_mps, "heading_deg_per_10s": heading * per10,
                                 "heading_end_to_end_deg_per_10s": m.heading_drift_deg * per10,
                                 "lateral_m_per_10s": m.lateral_drift_m * per10, "fell": m.fell})
                    print(f"# straight {gait} mu {mu} {rows[-1]['loop']}: {rows[-1]['heading_deg_per_10s']:+.1f} deg, "
                          f"{rows[-1]['lateral_m_per_10s']:+.3f} m per 10 s", file=sys.stderr, flush=True)
    return rows


def ros_rows(quick: bool, gaits: list[str] | tuple[str, ...] = ("walk", "trot"), mapping: str = MAPPING) -> dict:
    """The ROS part. --quick: walk only, closed loop only, short runs, no square, at real-time factor 1."""
    from cmd_vel_rig import CmdVelRig, planar
    out: dict = {"tracking": [], "turning": [], "square": [], "teleop_loss": [], "gait_switch": [],
                 "gait_auto": [], "cpg_rate_hz": []}
    judged = 2.0 if quick else 20.0
    maps = load_speed_map(mapping, load_steering_config(mapping=mapping))
    speeds = {"walk": [0.2] if quick else [0.1, 0.2, 0.3], "trot": [0.2, 0.3, 0.45]}
    loops = ("closed",) if quick else ("open", "closed")
    for loop in loops:
        feedback = "imu" if loop == "closed" else "none"
        # open loop through ROS: the walk only (the friction sweep has both gaits open and closed loop)
        for gait in [g for g in (("walk",) if quick or loop == "open" else ("walk", "trot")) if g in gaits]:
            args = ["-p", f"gait:={gait}", "-p", f"mapping:={mapping}", "-p", f"feedback:={feedback}"]
            with CmdVelRig(cpg_args=args, name="bench_steering", real_time_factor=1.0 if quick else 0.5) as rig:
                rig.reset()
                for v in speeds[gait] if loop == "closed" else [0.2]:
                    rig.drive(v, 0.0, 1.0 if quick else 3.0)
                    t0 = rig.now()
                    rig.drive(v, 0.0, judged)
                    p = planar(rig.odom_since(t0))
                    out["tracking"].append({"gait": gait, "loop": loop, "command_mps": v, **p,
                                            "map_max_mps": maps[gait].speed_range_mps[1],
                                            "error_rel": (p["speed_mps"] - v) / v})
                    rig.reset()
                for tv, w in ((0.2, 0.3),) if quick else [(tv, w) for tv in TURN_SPEEDS_MPS for w in (0.3, -0.3)]:
                    rig.drive(tv, w, 1.0 if quick else 2.0)
                    t0 = rig.now()
                    rig.drive(tv, w, 2.0 if quick else 8.0)
                    p = planar(rig.odom_since(t0))
                    out["turning"].append({"gait": gait, "loop": loop, "command_rad_s": w, "command_mps": tv, **p,
                                           "error_rel": (p["yaw_rate_rad_s"] - w) / abs(w)})
                    rig.reset()
                if not quick:   # the walk open and closed loop, the trot closed loop
                    out["square"].append({"loop": loop, "gait": gait, **square(rig)})
                    rig.reset()
                if gait == "walk":
                    out["gait_switch"].append({"loop": loop, **gait_switches(rig, quick)})
                    rig.reset()
                if gait == "walk" and loop == "closed" and not quick:
                    out["gait_auto"].append(gait_auto(rig))
                    rig.reset()
                if loop == "closed":
                    out["teleop_loss"].append({"gait": gait, **teleop_loss(rig, 1.5 if quick else 3.0)})
                    rig.reset()
                out["cpg_rate_hz"].append({"gait": gait, "loop": loop, "achieved": rig.achieved_rate_hz()})
                print(f"# ROS {loop} {gait} done", file=sys.stderr, flush=True)
    return out


def square(rig, sides: int = 4, side_m: float = 1.5, v: float = 0.2, w: float = 0.3) -> dict:
    """The commanded square: straight at v for side_m / v, then a 90 deg left turn at w (the commanded path's
    corners are arcs at the gait's slowest speed, so the commanded path closes as well)."""
    start = rig.odom[-1]
    turn_v = 0.05
    for _ in range(sides):
        rig.drive(v, 0.0, side_m / v)
        rig.drive(turn_v, w, (math.pi / 2) / w)
    rig.publish(0.0, 0.0)
    rig.spin_for(1.5)
    end = rig.odom[-1]
    path = rig.odom_since(start[0])
    return {"sides": sides, "close_error_m": float(math.hypot(end[1] - start[1], end[2] - start[2])),
            "heading_change_deg": math.degrees(float(np.unwrap(path[:, 3])[-1] - path[0, 3])),
            "path_xy": path[::20, 1:3].round(3).tolist()}


def gait_switches(rig, quick: bool) -> dict:
    from std_msgs.msg import String
    pub = rig.node.create_publisher(String, "cpg/gait", 10)
    rig.drive(0.2, 0.0, 1.5 if quick else 3.0)
    t0 = rig.now()
    for gait in ("trot", "walk"):
        pub.publish(String(data=gait))
        rig.drive(0.2, 0.0, 1.5 if quick else 5.0)
    path = rig.odom_since(t0)
    rig.node.destroy_publisher(pub)
    yaw = np.unwrap(path[:, 3])
    return {"heading_change_deg": math.degrees(heading_change(path[:, 0], yaw)),
            "heading_change_samples_deg": math.degrees(float(yaw[-1] - yaw[0])),
            "max_heading_dev_deg": math.degrees(float(np.max(np.abs(yaw - yaw[0]))))}


def gait_auto(rig, steps: tuple[float, ...] = (0.10, 0.35, 0.10), step_s: float = 10.0) -> dict:
    """`gait: auto` from the walk: each speed for step_s, judged over its last 5 s; the heading over the run."""
    from std_msgs.msg import String
    pub = rig.node.create_publisher(String, "cpg/gait", 10)
    pub.publish(String(data="auto"))
    t0, speeds = rig.now(), []
    for v in steps:
        rig.drive(v, 0.0, step_s - 5.0)
        t = rig.now()
        rig.drive(v, 0.0, 5.0)
        speeds.append(planar(rig.odom_since(t))["speed_mps"])
    path = rig.odom_since(t0)
    pub.publish(String(data="walk"))   # auto off again for what follows
    rig.spin_for(0.5)
    rig.node.destroy_publisher(pub)
    return {"commands_mps": list(steps), "speeds_mps": speeds,
            "errors_rel": [(m - v) / v for m, v in zip(speeds, steps)],
            "heading_change_deg": math.degrees(heading_change(path[:, 0], np.unwrap(path[:, 3])))}


def teleop_loss(rig, drive_s: float = 3.0) -> dict:
    rig.drive(0.2, 0.0, drive_s)
    last = rig.now()
    rig.silence(2.5)
    stopped = [t for t, r in rig.amplitude if t > last and abs(r) < 0.2]
    return {"stop_after_s": (stopped[0] - last) if stopped else math.nan, "goal_s": 0.5 + CYCLE_S}


def table(result: dict) -> str:
    lines = ["| part | gait | condition | open loop | closed loop | goal |", "|---|---|---|---|---|---|"]
    by = {}
    for r in result["straight"]:
        by.setdefault((r["gait"], r["friction"]), {})[r["loop"]] = r
    for (gait, mu), d in by.items():
        cell = {k: f"{v['heading_deg_per_10s']:+.1f} deg, {v['lateral_m_per_10s']:+.2f} m" for k, v in d.items()}
        lines.append(f"| straight /10 s | {gait} | mu {mu} | {cell.get('open', '-')} | {cell.get('closed', '-')} "
                     f"| < 5 deg, < 0.3 m |")
    ros = result["ros"]
    for key, fmt, goal in (("tracking", lambda r: f"{r['speed_mps']:.3f} m/s ({r['error_rel']:+.0%})", "+-15 %"),
                           ("turning", lambda r: f"{r['yaw_rate_rad_s']:+.3f} rad/s ({r['error_rel']:+.0%})",
                            "+-25 %")):
        rows: dict = {}
        for r in ros.get(key, []):
            cmd = (f"{r['command_rad_s']:+g} rad/s at {r.get('command_mps', 0.1):g} m/s" if key == "turning"
                   else f"{r['command_mps']:+g}")
            rows.setdefault((r["gait"], cmd), {})[r["loop"]] = fmt(r)
        for (gait, cmd), d in rows.items():
            lines.append(f"| {key} | {gait} | {cmd} | {d.get('open', '-')} | {d.get('closed', '-')} | {goal} |")
    squares: dict = {}
    for r in ros.get("square", []):
        squares.setdefault(r.get("gait", "walk"), {})[r["loop"]] = f"{r['close_error_m']:.2f} m ({r['sides']} sides)"
    for gait, sq in squares.items():
        lines.append(f"| square 1.5 m | {gait} | 0.2 m/s, 0.3 rad/s | {sq.get('open', '-')} | {sq.get('closed', '-')} "
                     f"| < 0.3 m |")
    gs = {r["loop"]: f"{r['heading_change_deg']:+.1f} deg" for r in ros.get("gait_switch", [])}
    if gs:
        lines.append(f"| gait switches | walk-trot-walk | 0.2 m/s | {gs.get('open', '-')} | {gs.get('closed', '-')} "
                     f"| < 10 deg |")
    for r in ros.get("gait_auto", []):
        speeds = " / ".join(f"{m:.3f} ({e:+.0%})" for m, e in zip(r["speeds_mps"], r["errors_rel"]))
        commands = " -> ".join(f"{v:g}" for v in r["commands_mps"])
        lines.append(f"| gait auto | walk/trot | {commands} m/s | - | {speeds}, heading "
                     f"{r['heading_change_deg']:+.1f} deg | +-15 %, < 10 deg |")
    for r in ros.get("teleop_loss", []):
        lines.append(f"| teleop loss | {r['gait']} | 10 Hz stream stops | - | stance after {r['stop_after_s']:.2f} s "
                     f"| <= {r['goal_s']:.2f} s |")
    rates = ", ".join(f"{r['gait']}/{r['loop']} {r['achieved']:.0f} Hz" for r in ros.get("cpg_rate_hz", []))
    if rates:
        lines.append(f"\ncpg_node achieved rate (of 200 Hz, node clock): {rates}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = bench_parser(__doc__, "shorter runs, fewer rows (a smoke check)")
    parser.add_argument("--no-ros", action="store_true", help="only the sans-ROS friction sweep")
    parser.add_argument("--gaits", nargs="+", choices=("walk", "trot"), default=["walk", "trot"],
                        help="measure only these gaits (e.g. after changing one gait's steering)")
    parser.add_argument("--mapping", default=MAPPING, help=f"mapping profile (default: cpg_node's, {MAPPING})")
    args = parser.parse_args(argv)
    started = time.time()
    result = {"benchmark": "steering", "quick": args.quick, "mapping": args.mapping, "goals": GOALS,
              "straight": straight_sweep(4.0 if args.quick else 10.0, [0.9] if args.quick else [0.6, 0.9, 1.2],
                                         ["walk"] if args.quick else args.gaits, 0.2, args.mapping)}
    opened = [r for r in result["straight"] if r["loop"] == "open"]
    result["open_loop"] = {"runs": len(opened),   # the same-run baseline: open loop beside closed loop
                           "worst_heading_deg_per_10s": max(abs(r["heading_deg_per_10s"]) for r in opened)}
    result["ros"] = {} if args.no_ros else ros_rows(args.quick, args.gaits, args.mapping)
    result["wall_s"] = time.time() - started
    print(table(result))
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
