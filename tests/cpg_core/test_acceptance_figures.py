"""Acceptance (issue 2, item 10): every figure the command writes is labelled, and Fig. 6 has its three panels
(a) walk-trot-pace, (b) trot-walk-bound, (c) the direct trot-pace switch.

Spies on the figures module's save step to inspect each matplotlib figure before it is written.
"""
import matplotlib

matplotlib.use("Agg")

import cpg_core.figures as figures  # noqa: E402
from support.figures import EXPECTED, check_png  # noqa: E402

PAPER_FIGURES = {"fig01", "fig04", "fig05", "fig06", "fig10", "fig12"}


def test_every_figure_is_labelled_and_fig6_has_its_three_panels(tmp_path, monkeypatch):
    seen = {}
    save = figures._save

    def spy(fig, out, name):
        seen[name] = {
            "axes": [(ax.get_xlabel(), ax.get_ylabel(), len(ax.lines) + len(ax.collections) + len(ax.patches))
                     for ax in fig.axes],
            "titles": [fig.get_suptitle()] + [sub.get_suptitle() for sub in getattr(fig, "subfigs", [])]
                      + [ax.get_title() for ax in fig.axes],
        }
        return save(fig, out, name)
    monkeypatch.setattr(figures, "_save", spy)
    assert figures.main(["--out", str(tmp_path)]) == 0
    assert {n[:5] for n in seen} >= PAPER_FIGURES
    assert set(EXPECTED) <= set(seen)
    for name in EXPECTED:                                 # written, a real picture (not a blank canvas)
        check_png(tmp_path / f"{name}.png")
    for name, info in seen.items():
        axes = info["axes"]
        assert axes and all(n > 0 for _, _, n in axes), (name, axes)           # every panel draws something
        assert any(x for x, _, _ in axes), f"{name}: no x axis label"
        assert all(y or n > 5 for _, y, n in axes), (name, axes)              # y labelled (gait bars excepted)
        assert any(t for t in info["titles"]), f"{name}: no title"
    fig6 = " ".join(seen["fig06_gait_transitions"]["titles"])
    for panel in ("(a) walk - trot - pace", "(b) trot - walk - bound", "(c) direct switch trot - pace"):
        assert panel in fig6, fig6
