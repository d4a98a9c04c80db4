"""The sensory feedback closed on the ERS-7's own sensors: cpg_node (sensory_feedback on) drives aibo_node, which
talks to the mock URBI server; the paw switches feed the phase term and the accelerometer (no gyroscope) the
posture reflex, as cpg_node's /diagnostics shows."""
import pytest
from diagnostic_msgs.msg import DiagnosticArray

from support.processes import NodeProcess

pytestmark = pytest.mark.timeout(90)


def test_paw_switches_and_accelerometer_close_the_feedback_loop(server, probe):
    diag: dict = {}

    def on_diag(msg: DiagnosticArray) -> None:
        for st in msg.status:
            if st.name.endswith(": CPG"):
                diag.clear()
                diag.update({kv.key: kv.value for kv in st.values})

    probe.node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    with NodeProcess("aibo_bridge", "aibo_node", ["--ros-args", "-p", f"port:={server.port}"]) as aibo, \
            NodeProcess("cpg_ros", "cpg_node", ["--ros-args", "-p", "sensory_feedback:=true"]) as cpg:
        aibo.wait_for_line("connected to 127.0.0.1", 15)
        cpg.wait_for_line("publishing", 30)
        probe.spin_until(lambda: diag.get("phase_feedback_state") == "active"
                         and diag.get("posture_reflex_state") == "active"
                         and float(diag.get("posture_reflex_weight", 0)) > 0.5, 40,
                         "both feedback terms active on the ERS-7's sensors")
        assert int(diag["foot_contacts_messages"]) > 0 and int(diag["imu_messages"]) > 0
        assert diag["posture_reflex_rates"].startswith("none")   # the ERS-7 has no gyroscope
        assert diag["last_rejection_reason"] in ("", "none"), diag["last_rejection_reason"]
        assert cpg.alive() and aibo.alive()
