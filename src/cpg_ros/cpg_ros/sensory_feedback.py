"""cpg_node's sensory feedback inputs: ``foot_contacts`` and ``imu`` into cpg_core.feedback, as both bridges
publish them.

- ``foot_contacts`` (sensor_msgs/JointState, names ``lf_foot``, ``rf_foot``, ``rh_foot``, ``lh_foot``): the loads
  are ``effort`` (normal force, N: sim_node) when it has one value per name, else ``position`` (1 pressed /
  0 released: the ERS-7's paw switches, aibo_node).
- ``imu`` (sensor_msgs/Imu, REP 145): roll and pitch from ``orientation``; without one (covariance[0] = -1, the
  ERS-7) from ``linear_acceleration``'s gravity direction; rates from ``angular_velocity`` x / y when provided.
- Parameters (run time): ``sensory_feedback`` on/off, ``phase_feedback_gain_scale`` and
  ``posture_reflex_gain_scale`` (times the gains of ``sensory_feedback_file``).
A message that fails validation is rejected with the reason (cpg_node_kit.rejections) and changes nothing; a
silent topic makes its term stale, which fades it out (cpg_core.feedback) and says so on /diagnostics.
"""
from __future__ import annotations

from typing import Any, Callable

from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Imu, JointState

from cpg_core.errors import CpgConfigError, finite
from cpg_core.feedback import load_feedback_config, roll_pitch_of_quaternion, tilt_from_gravity
from cpg_node_kit.polled_inputs import PolledInputs

PARAMETERS = ("sensory_feedback", "phase_feedback_gain_scale", "posture_reflex_gain_scale")
MAX_GAIN_SCALE = 3.0
TERM_NAMES = {"phase": "phase_feedback", "posture": "posture_reflex"}


class SensoryFeedbackInput:
    """Subscriptions, run-time parameters and diagnostics of the controller's sensory feedback."""

    def __init__(self, node: Node, ctrl: Any, params: dict[str, Any],
                 reject: Callable[[str, Exception], None], sensors: PolledInputs) -> None:
        self.node, self.ctrl, self._reject = node, ctrl, reject
        self.base = load_feedback_config(params["sensory_feedback_file"])
        self.values = {name: params[name] for name in PARAMETERS}
        for name in PARAMETERS:
            self.values[name] = self.check(name, self.values[name])
        self.feedback = ctrl.enable_feedback(self.base)
        self._configure()
        self.messages = {"foot_contacts": 0, "imu": 0}
        self._feet = [f"{leg.lower()}_foot" for leg in ctrl.profile.legs]
        # read by the tick (sensors.poll): a 200 Hz stream costs no executor wake-ups
        sensors.subscribe(JointState, "foot_contacts", self._on_contacts, qos_profile_sensor_data)
        sensors.subscribe(Imu, "imu", self._on_imu, qos_profile_sensor_data)

    # ---- parameters ------------------------------------------------------------------------------------------
    def check(self, name: str, value: Any) -> Any:
        if name == "sensory_feedback":
            if not isinstance(value, bool):
                raise CpgConfigError(name, value, "true or false")
            return value
        return finite(name, value, 0.0, MAX_GAIN_SCALE, unit="(x the gains of sensory_feedback_file)")

    def apply(self, name: str, value: Any) -> None:
        self.values[name] = self.check(name, value)
        self._configure()

    def _configure(self) -> None:
        v = self.values
        self.feedback.configure(self.base.scaled(v["phase_feedback_gain_scale"], v["posture_reflex_gain_scale"]))
        self.feedback.set_enabled(v["sensory_feedback"])

    def descriptions(self) -> dict[str, tuple[str, str]]:
        return {
            "sensory_feedback": ("sensory feedback on/off (foot_contacts -> phases, imu -> joint centres)",
                                 "true or false"),
            "phase_feedback_gain_scale": ("factor on sensory_feedback_file's phase gain sigma",
                                          f"a finite number in [0, {MAX_GAIN_SCALE:g}]"),
            "posture_reflex_gain_scale": ("factor on sensory_feedback_file's posture reflex gains",
                                          f"a finite number in [0, {MAX_GAIN_SCALE:g}]"),
        }

    # ---- inputs ----------------------------------------------------------------------------------------------
    def _on_contacts(self, msg: JointState) -> None:
        try:
            names = list(msg.name)
            missing = [f for f in self._feet if f not in names]
            if missing:
                raise CpgConfigError("foot_contacts names", names, f"the feet {self._feet} (missing {missing})")
            source = msg.effort if len(msg.effort) == len(names) else msg.position
            if len(source) != len(names):
                raise CpgConfigError("foot_contacts", f"{len(names)} names, {len(msg.position)} positions, "
                                     f"{len(msg.effort)} efforts", "one position (1/0) or effort (N) per name")
            self.feedback.set_loads([float(source[names.index(f)]) for f in self._feet])
        except CpgConfigError as exc:
            self._reject("foot_contacts message", exc)
            return
        self.messages["foot_contacts"] += 1

    def _on_imu(self, msg: Imu) -> None:
        try:
            if msg.orientation_covariance[0] != -1.0:
                o = msg.orientation
                roll, pitch = roll_pitch_of_quaternion(o.x, o.y, o.z, o.w)
            elif msg.linear_acceleration_covariance[0] != -1.0:
                a = msg.linear_acceleration
                roll, pitch = tilt_from_gravity([a.x, a.y, a.z])
            else:
                raise CpgConfigError("imu", "no orientation and no linear_acceleration (covariance[0] = -1)",
                                     "an orientation or an accelerometer reading (REP 145)")
            if msg.angular_velocity_covariance[0] != -1.0:
                self.feedback.set_attitude(roll, pitch, msg.angular_velocity.x, msg.angular_velocity.y)
            else:
                self.feedback.set_attitude(roll, pitch)
        except CpgConfigError as exc:
            self._reject("imu message", exc)
            return
        self.messages["imu"] += 1

    # ---- diagnostics -----------------------------------------------------------------------------------------
    def diagnostics(self) -> tuple[list[str], dict[str, str]]:
        """(problems, values): a term on but stale is a problem (WARN); its state, weight and input age."""
        problems, values = [], {"sensory_feedback": str(self.values["sensory_feedback"]).lower()}
        topics = {"phase": "foot_contacts", "posture": "imu"}
        for term, st in self.feedback.status().items():
            key = TERM_NAMES[term]
            values[f"{key}_state"] = st.state
            values[f"{key}_weight"] = f"{st.weight:.3f}"
            values[f"{key}_input_age_s"] = "none" if st.age_s == float("inf") else f"{st.age_s:.3f}"
            values[f"{topics[term]}_messages"] = str(self.messages[topics[term]])
            if st.state == "stale":
                problems.append(f"{key} stale: no {topics[term]} message for {st.age_s:.2f} s (fading out)")
        if self.values["sensory_feedback"] and self.messages["imu"] and not self.feedback.has_rates:
            values["posture_reflex_rates"] = "none (imu without angular_velocity): tilt terms only"
        return problems, values
