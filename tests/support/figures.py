"""What a written paper figure must be: the files cpg_figures writes, each a real PNG picture."""
import struct

EXPECTED = ("fig01_oscillator_frequency_amplitude", "fig04_gait_patterns", "fig05_walk_perturbation",
            "fig06_gait_transitions", "fig07_reference_locus", "fig10_reference_fft", "fig12_aibo_cpg_outputs")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == PNG_SIGNATURE, "not a PNG file"
    assert data[12:16] == b"IHDR"
    assert data.rstrip(b"\x00")[-8:-4] == b"IEND", "truncated PNG (no IEND chunk)"
    return struct.unpack(">II", data[16:24])


def check_png(path) -> None:
    data = path.read_bytes()
    width, height = _png_size(data)
    assert 600 <= width <= 3000 and 400 <= height <= 3000, (path.name, width, height)
    assert len(data) > 20_000, (path.name, len(data))   # a blank canvas compresses to a few kB
