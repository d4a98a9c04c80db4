"""`cpg_figures` as a user runs it: the installed executable (found like `ros2 run cpg_core cpg_figures`)."""
import struct
import subprocess

import pytest

from support.processes import executable_path, ros_env

EXPECTED = ("fig01_oscillator_frequency_amplitude", "fig04_gait_patterns", "fig05_walk_perturbation",
            "fig06_gait_transitions", "fig07_reference_locus", "fig10_reference_fft", "fig12_aibo_cpg_outputs")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == PNG_SIGNATURE, "not a PNG file"
    assert data[12:16] == b"IHDR"
    assert data.rstrip(b"\x00")[-8:-4] == b"IEND", "truncated PNG (no IEND chunk)"
    return struct.unpack(">II", data[16:24])


@pytest.mark.timeout(60)
def test_cpg_figures_writes_every_figure(tmp_path):
    exe = executable_path("cpg_core", "cpg_figures")
    out = tmp_path / "figures"
    proc = subprocess.run([str(exe), "--out", str(out)], env=ros_env({"MPLBACKEND": "Agg"}),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    for name in EXPECTED:
        path = out / f"{name}.png"
        assert path.is_file(), f"{name}.png missing; stdout: {proc.stdout}"
        assert f"wrote {path}" in proc.stdout
        data = path.read_bytes()
        width, height = _png_size(data)
        assert 600 <= width <= 3000 and 400 <= height <= 3000, (name, width, height)
        assert len(data) > 20_000, (name, len(data))   # a blank canvas compresses to a few kB


def test_cpg_figures_rejects_an_unknown_figure(tmp_path):
    exe = executable_path("cpg_core", "cpg_figures")
    proc = subprocess.run([str(exe), "--out", str(tmp_path), "--only", "1,99"], env=ros_env(),
                          capture_output=True, text=True, timeout=30)
    assert proc.returncode == 2
    assert "--only = '99' is not allowed" in proc.stderr and "1, 4, 5, 6, 7, 10, 12" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not list(tmp_path.glob("*.png"))
