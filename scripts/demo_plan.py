"""The demo's command script, read from config/demo_plan.yaml: literal `ros2` command lines with start times."""
from __future__ import annotations

import shlex
from dataclasses import dataclass

import yaml
from ros2_commands import pub_options

from cpg_core.config import load_yaml


@dataclass(frozen=True)
class Step:
    at_s: float          # seconds after driving starts
    command: str         # a `ros2 ...` command line
    hold_s: float = 0.0  # how long the run goes on after the last step
    gait: str | None = None  # the gait this step selects, if it is a gait command

    def topic_command(self) -> tuple[str, object] | None:
        """(topic, data) of a `ros2 topic pub` step, else None."""
        args = shlex.split(self.command)
        if args[1:3] != ["topic", "pub"]:
            return None
        _, rest = pub_options(args[3:])
        topic, payload = [a for a in rest if not a.startswith("-")][0], yaml.safe_load(args[-1])
        return topic, payload.get("data", payload) if isinstance(payload, dict) else payload

    def twist(self) -> tuple[float, float] | None:
        """(linear.x, angular.z) of a cmd_vel step, else None."""
        command = self.topic_command()
        if command is None or not command[0].endswith("cmd_vel"):
            return None
        payload = command[1] if isinstance(command[1], dict) else {}
        return (float((payload.get("linear") or {}).get("x", 0.0)), float((payload.get("angular") or {}).get("z", 0.0)))

    @property
    def label(self) -> str:
        """Short name for plots and tables: `gait: trot`, `frequency: 1.5`, `stop`."""
        command = self.topic_command()
        twist = self.twist()
        if twist is not None:
            return f"cmd_vel: x {twist[0]:g} m/s, z {twist[1]:g} rad/s"
        if command is not None:
            return f"{command[0].rsplit('/', 1)[-1]}: {command[1]}"
        args = shlex.split(self.command)
        if args[1:3] == ["service", "call"]:
            return args[3].rsplit("/", 1)[-1]
        return self.command


def _gait_of(command: str) -> str | None:
    topic_value = Step(0.0, command).topic_command()
    return str(topic_value[1]) if topic_value and topic_value[0].endswith("/gait") else None


def load_plan(name: str = "demo_plan.yaml", time_scale: float = 1.0) -> list[Step]:
    data = load_yaml(name)
    steps = [Step(float(s["at_s"]) * time_scale, str(s["command"]), float(s.get("hold_s", 0.0)) * time_scale,
                  _gait_of(str(s["command"])))
             for s in data["steps"]]
    if not steps or steps[0].gait is None:
        raise ValueError(f"{name}: the first step must select a gait (got {steps[:1]})")
    return steps


def settle_seconds(name: str = "demo_plan.yaml", time_scale: float = 1.0) -> float:
    return float(load_yaml(name).get("settle_s", 2.0)) * time_scale
