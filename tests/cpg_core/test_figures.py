"""`cpg_figures` as a user runs it: the installed executable (found like `ros2 run cpg_core cpg_figures`)."""
import subprocess

import pytest

from support.figures import check_png
from support.processes import executable_path, ros_env


@pytest.mark.timeout(60)
def test_installed_cpg_figures_writes_a_figure(tmp_path):
    """The executable end to end, on one figure (every figure: test_acceptance_figures, in process)."""
    exe = executable_path("cpg_core", "cpg_figures")
    out = tmp_path / "figures"
    proc = subprocess.run([str(exe), "--out", str(out), "--only", "6"], env=ros_env({"MPLBACKEND": "Agg"}),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    path = out / "fig06_gait_transitions.png"
    assert path.is_file() and f"wrote {path}" in proc.stdout, proc.stdout
    check_png(path)


def test_cpg_figures_rejects_an_unknown_figure(tmp_path):
    exe = executable_path("cpg_core", "cpg_figures")
    proc = subprocess.run([str(exe), "--out", str(tmp_path), "--only", "1,99"], env=ros_env(),
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2
    assert "--only = '99' is not allowed" in proc.stderr and "1, 4, 5, 6, 7, 10, 12" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not list(tmp_path.glob("*.png"))
