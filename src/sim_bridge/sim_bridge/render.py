"""Pictures of the simulated AIBO: PyBullet's TinyRenderer (works headless, in DIRECT mode) with a camera that
follows the trunk, written as animated GIFs and contact sheets with a text overlay.

    with RobotRenderer() as r:                 # a kinematic copy of the robot in its own PyBullet client
        r.show(snapshot)                       # trunk pose + joint angles, e.g. from a recording
        image = r.frame(["trot 2.0 Hz"])       # PIL image
    write_gif(images, path, fps)

Posing a copy (rather than rendering inside the physics world) keeps the renderer out of the simulation: the demo
renders from its recording after the run. Settings: config/render.yaml.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pybullet as pb
from PIL import Image, ImageDraw, ImageFont

from cpg_core.config import load_yaml

from .physics import AiboSim


def render_settings(name: str = "render.yaml") -> dict[str, Any]:
    """config/render.yaml: camera, light, colours, floor, film."""
    return load_yaml(name)


@dataclass(frozen=True)
class Snapshot:
    """The robot's state at one instant: time (s), trunk position (m) and quaternion (x, y, z, w), joints (rad)."""
    t: float
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    joints: tuple[float, ...]


def snapshots_at(times: Sequence[float], state_t: np.ndarray, state_q: np.ndarray, pose_t: np.ndarray,
                 pose_xyz: np.ndarray, pose_quat: np.ndarray) -> list[Snapshot]:
    """Snapshots at `times` from recorded series (the latest sample at or before each time)."""
    def at(series_t: np.ndarray, t: float) -> int:
        return int(np.clip(np.searchsorted(series_t, t, side="right") - 1, 0, len(series_t) - 1))
    out = []
    for t in times:
        i, k = at(state_t, t), at(pose_t, t)
        out.append(Snapshot(float(t), tuple(pose_xyz[k]), tuple(pose_quat[k]), tuple(state_q[i])))
    return out


def film_times(start: float, end: float, fps: float, seconds: float) -> np.ndarray:
    """Frame times of a film of the last `seconds` of [start, end] at `fps`."""
    first = max(start, end - seconds)
    return np.arange(first, end, 1.0 / fps)


class RobotRenderer:
    """Renders the ERS-7 model with a trunk-following camera (TinyRenderer, no window)."""

    def __init__(self, settings: dict[str, Any] | None = None, profile: str = "aibo_ers7",
                 physics_config: str = "sim_physics.yaml") -> None:
        self.settings = settings or render_settings()
        self.sim = AiboSim(profile=profile, config=physics_config)   # never stepped: only posed
        c = self.sim.client_id
        self._joint_index = {pb.getJointInfo(self.sim.robot, j, physicsClientId=c)[1].decode(): j
                             for j in range(pb.getNumJoints(self.sim.robot, physicsClientId=c))}
        self._indices = [self._joint_index[n] for n in self.sim.joint_names]
        self._dress(c)
        # TinyRenderer would draw the collision plane (most of a frame's cost); `_floor` draws the floor instead.
        pb.removeBody(self.sim.plane, physicsClientId=c)
        cam = self.settings["camera"]
        self.width, self.height = int(cam["width_px"]), int(cam["height_px"])
        self._projection = pb.computeProjectionMatrixFOV(float(cam["fov_deg"]), self.width / self.height,
                                                          float(cam["near_m"]), float(cam["far_m"]))
        self._rays: np.ndarray | None = None
        size = int(self.settings["film"]["overlay_font_px"])
        self._font = ImageFont.load_default(size=size)

    def _dress(self, c: int) -> None:
        """Colours for the bare URDF (it has no materials)."""
        colours = self.settings["colours"]
        pb.changeVisualShape(self.sim.robot, -1, rgbaColor=colours["trunk"], physicsClientId=c)
        for j in range(pb.getNumJoints(self.sim.robot, physicsClientId=c)):
            pb.changeVisualShape(self.sim.robot, j, rgbaColor=colours["legs"], physicsClientId=c)

    def show(self, snap: Snapshot) -> None:
        """Put the robot in the snapshot's pose (kinematic: no physics)."""
        self.sim.set_base_pose(snap.position, snap.orientation)
        c = self.sim.client_id
        for j, q in zip(self._indices, snap.joints):
            pb.resetJointState(self.sim.robot, j, float(q), physicsClientId=c)

    def pixels(self) -> np.ndarray:
        """The current state seen from the following camera, (height, width, 3) uint8.

        TinyRenderer draws the robot only; the floor (a checkerboard fixed in the world, with a soft shadow under
        the trunk) is ray-cast here with numpy: TinyRenderer spends most of a frame filling a floor's pixels.
        """
        cam, light = self.settings["camera"], self.settings["light"]
        pos, orn = self.sim.base_pose()
        heading = np.degrees(pb.getEulerFromQuaternion(orn)[2])
        target = [float(pos[0]), float(pos[1]), float(cam["target_height_m"])]
        view = pb.computeViewMatrixFromYawPitchRoll(
            target, float(cam["distance_m"]), heading - 90.0 + float(cam["yaw_from_heading_deg"]),
            float(cam["pitch_deg"]), 0.0, 2)
        _, _, rgba, depth, _ = pb.getCameraImage(
            self.width, self.height, view, self._projection, renderer=pb.ER_TINY_RENDERER,
            shadow=0, lightDirection=list(light["direction"]), flags=pb.ER_NO_SEGMENTATION_MASK,
            physicsClientId=self.sim.client_id)
        robot = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3]
        empty = np.asarray(depth, dtype=np.float32).reshape(self.height, self.width) > 1.0 - 1e-6   # far plane
        image = self._floor(np.asarray(view, dtype=float).reshape(4, 4).T, pos)
        image[~empty] = robot[~empty]
        return image

    def _floor(self, view: np.ndarray, trunk: np.ndarray) -> np.ndarray:
        """Floor and sky for every pixel: rays from the camera (view: world -> camera, row-major) to z = 0."""
        floor = self.settings["floor"]
        if self._rays is None:       # camera-frame ray per pixel, (H * W, 3): fixed by the projection
            half = np.tan(np.radians(float(self.settings["camera"]["fov_deg"])) / 2)
            u = (2 * (np.arange(self.width) + 0.5) / self.width - 1) * half * self.width / self.height
            v = (1 - 2 * (np.arange(self.height) + 0.5) / self.height) * half
            uu, vv = np.meshgrid(u, v)
            self._rays = np.stack([uu.ravel(), vv.ravel(), -np.ones(uu.size)], axis=1).astype(np.float32)
        to_world = np.linalg.inv(view)
        origin = to_world[:3, 3]
        rays = self._rays @ to_world[:3, :3].T.astype(np.float32)
        image = np.empty((rays.shape[0], 3), dtype=np.float32)
        image[:] = floor["sky"]
        down = np.flatnonzero(rays[:, 2] < -1e-6)
        r = rays[down]
        s = -origin[2] / r[:, 2]                           # distance along the ray to the floor
        x, y = origin[0] + s * r[:, 0], origin[1] + s * r[:, 1]
        tile = float(floor["tile_m"])
        light_tile = (np.floor(x / tile) + np.floor(y / tile)) % 2 == 0
        light, dark = np.asarray(floor["light"], np.float32), np.asarray(floor["dark"], np.float32)
        colour = np.where(light_tile[:, None], light, dark)
        # Far tiles alias into noise: fade them into their mean colour.
        fade = np.clip((s - float(floor["fade_start_m"])) / float(floor["fade_length_m"]), 0, 1)[:, None]
        colour += fade * ((light + dark) / 2 - colour)
        radius = float(floor["shadow_radius_m"])
        colour *= 1 - float(floor["shadow_strength"]) * np.exp(
            -((x - trunk[0]) ** 2 + (y - trunk[1]) ** 2) / radius ** 2)[:, None]
        image[down] = colour
        return image.reshape(self.height, self.width, 3).astype(np.uint8)

    def frame(self, lines: Sequence[str] = ()) -> Image.Image:
        """`pixels` as an image with `lines` of text overlaid at the top left."""
        image = Image.fromarray(self.pixels())
        if lines:
            draw = ImageDraw.Draw(image)
            text = "\n".join(lines)
            box = draw.multiline_textbbox((6, 4), text, font=self._font)
            draw.rectangle((box[0] - 3, box[1] - 2, box[2] + 3, box[3] + 2), fill=(0, 0, 0))
            draw.multiline_text((6, 4), text, font=self._font, fill=(255, 255, 255))
        return image

    def close(self) -> None:
        self.sim.close()

    def __enter__(self) -> "RobotRenderer":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def write_gif(frames: Sequence[Image.Image], path: Path, fps: float, colours: int) -> int:
    """An endlessly looping GIF playing at `fps`, with one shared `colours`-entry palette; returns its size."""
    if not frames:
        raise ValueError(f"{path}: no frames to write")
    palette = frames[len(frames) // 2].quantize(colors=colours, method=Image.Quantize.MEDIANCUT)
    images = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    path.parent.mkdir(parents=True, exist_ok=True)
    images[0].save(path, save_all=True, append_images=images[1:], duration=round(1000.0 / fps), loop=0,
                   optimize=True, disposal=1)
    return path.stat().st_size


def write_sheet(stills: Sequence[Image.Image], path: Path, columns: int) -> int:
    """The stills in a grid, `columns` wide, as a PNG; returns its size."""
    if not stills:
        raise ValueError(f"{path}: no stills to write")
    w, h = stills[0].size
    rows = -(-len(stills) // columns)
    sheet = Image.new("RGB", (columns * w, rows * h), (255, 255, 255))
    for k, still in enumerate(stills):
        sheet.paste(still, ((k % columns) * w, (k // columns) * h))
    path.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(path, optimize=True)
    return path.stat().st_size
