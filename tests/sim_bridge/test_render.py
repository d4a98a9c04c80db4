"""sim_bridge.render: TinyRenderer pictures of the model with a following camera, GIFs and contact sheets, and
the demo's films drawn from a recording (scripts/demo_render.py)."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from sim_bridge.render import RobotRenderer, Snapshot, film_times, snapshots_at, write_gif, write_sheet

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def renderer():
    with RobotRenderer() as r:
        yield r


def _stand(renderer, x: float = 0.0, yaw_quat=(0.0, 0.0, 0.0, 1.0)) -> Snapshot:
    return Snapshot(0.0, (x, 0.0, 0.14), yaw_quat, tuple(renderer.sim.stand_pose()))


def test_frame_shows_the_robot_over_a_floor_that_stays_in_the_world(renderer):
    renderer.show(_stand(renderer))
    a = renderer.pixels()
    assert a.shape == (renderer.height, renderer.width, 3) and a.dtype == np.uint8
    renderer.show(_stand(renderer, x=0.1))            # half a floor tile on: the camera follows the trunk
    b = renderer.pixels()
    centre = (slice(renderer.height // 3, 2 * renderer.height // 3), slice(renderer.width // 3, 2 * renderer.width // 3))
    assert np.abs(a[centre].astype(int) - b[centre]).mean() < 25, "the robot stays in the middle of the picture"
    assert np.abs(a.astype(int) - b).max() > 40, "the floor's tiles move past the camera"
    bent = Snapshot(0.0, (0.1, 0.0, 0.14), (0, 0, 0, 1), tuple(np.asarray(renderer.sim.stand_pose()) + 0.6))
    renderer.show(bent)
    assert np.abs(renderer.pixels().astype(int) - b).sum() > 0, "joint angles change the picture"


def test_overlay_text_is_drawn(renderer):
    renderer.show(_stand(renderer))
    plain, labelled = np.asarray(renderer.frame()), np.asarray(renderer.frame(["trot  2.00 Hz", "gait: trot"]))
    assert np.any(plain[:20, :60] != labelled[:20, :60]) and np.array_equal(plain[-20:], labelled[-20:])


def test_gif_and_contact_sheet(renderer, tmp_path):
    frames = []
    for k in range(5):
        renderer.show(_stand(renderer, x=0.03 * k))
        frames.append(renderer.frame([f"t = {k}"]))
    size = write_gif(frames, tmp_path / "film.gif", 12.5, 32)
    with Image.open(tmp_path / "film.gif") as gif:
        assert gif.n_frames == 5 and gif.info["duration"] == 80 and size < 200_000
    write_sheet(frames, tmp_path / "sheet.png", columns=4)
    with Image.open(tmp_path / "sheet.png") as sheet:
        assert sheet.size == (4 * renderer.width, 2 * renderer.height)
    with pytest.raises(ValueError, match="no frames"):
        write_gif([], tmp_path / "empty.gif", 12.5, 32)


def test_film_times_and_snapshots_from_series():
    assert np.allclose(film_times(0.0, 10.0, 12.5, 4.0)[:2], [6.0, 6.08])
    assert film_times(2.0, 3.0, 10.0, 4.0)[0] == 2.0
    t = np.array([0.0, 0.1, 0.2])
    q = np.array([[0.0] * 12, [1.0] * 12, [2.0] * 12])
    xyz, quat = np.array([[0.0, 0, 0.1], [1.0, 0, 0.1], [2.0, 0, 0.1]]), np.tile([0, 0, 0, 1.0], (3, 1))
    snaps = snapshots_at([0.15, 0.25], t, q, t, xyz, quat)
    assert [s.joints[0] for s in snaps] == [1.0, 2.0] and snaps[0].position[0] == 1.0


def test_demo_renders_one_film_and_sheet_per_segment_from_a_recording(tmp_path):
    from demo_plan import Step
    from demo_recorder import Recording
    from demo_render import render_films
    from cpg_core.profile import load_robot_profile
    from sim_bridge.physics import AiboSim
    with AiboSim() as sim:
        stand = sim.stand_pose().tolist()
    names = list(load_robot_profile("aibo_ers7").joint_names)
    t = np.arange(0.0, 1.0, 0.005).tolist()
    rec = Recording(joint_names=names, target_t=t, target_q=[stand] * len(t), state_t=t, state_q=[stand] * len(t),
                    odom_t=t, odom_xyz=[[0.2 * s, 0.0, 0.14] for s in t], odom_quat=[[0, 0, 0, 1.0]] * len(t))
    walk = Step(0.0, 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: walk}"', gait="walk")
    trot = Step(0.5, 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: trot}"', gait="trot")
    rec.marks = [(0.0, walk, 2.0), (0.5, trot, 2.0)]
    (tmp_path / "summary.md").write_text("# report\n")
    rows = render_films(rec, tmp_path)
    assert [r["gait"] for r in rows] == ["walk", "trot"]
    for row in rows:
        with Image.open(row["gif"]) as gif:
            assert gif.n_frames == row["frames"] == 7          # 0.5 s at 12.5 fps
        with Image.open(row["sheet"]) as sheet:
            assert sheet.size[0] > sheet.size[1]
    assert "render/0_gait__walk.gif" in (tmp_path / "summary.md").read_text()
