"""An mp4 of the ego view: the colour composite of each tick's input frame, with the policy's
predicted trajectory (dots) and the controller's path (line) drawn on top. 5 fps = real time
at the 0.2 s tick."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from cosim.observe.history import History
from cosim.raster.config import RasterConfig
from cosim.raster.montage import composite, draw_plan
from cosim.raster.rasterizer import Rasterizer
from cosim.raster.transform import SHIFT_BITS, apply, to_fixed
from cosim.world.roadmap import RoadMap
from cosim.world.route import EgoRoute

FPS = 5.0
_PATH = (255, 255, 0)  # BGR


class VideoWriter:
    """Write one frame per add_frame call; close() finishes the file."""

    def __init__(
        self,
        path: str | Path,
        roadmap: RoadMap,
        route: EgoRoute,
        config: RasterConfig | None = None,
        ablation: tuple[str, ...] = (),
    ) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.rasterizer = Rasterizer(roadmap, route, config)
        self.config = self.rasterizer.config
        self.ablation = ablation
        size = (self.config.width_px, self.config.height_px)
        self._writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter_fourcc(*"mp4v"), FPS, size)
        if not self._writer.isOpened():
            raise OSError(f"cannot open a video writer for {self.path}")
        self.n_frames = 0

    def add_frame(
        self,
        history: History,
        trajectory_xy_m: np.ndarray | None = None,
        controller_path_xy_m: np.ndarray | None = None,
    ) -> np.ndarray:
        """Render the newest history entry; returns the BGR image written."""
        frame = self.rasterizer.render(history, ablation=self.ablation)
        img = composite(frame, self.config)
        m = self.rasterizer.raster_from_world(history.ego)
        if controller_path_xy_m is not None and len(controller_path_xy_m) >= 2:
            pts = to_fixed(apply(m, np.asarray(controller_path_xy_m, dtype=float)))
            cv2.polylines(img, [pts], False, _PATH, 1, cv2.LINE_AA, SHIFT_BITS)
        if trajectory_xy_m is not None:
            draw_plan(img, apply(m, np.asarray(trajectory_xy_m, dtype=float).reshape(-1, 2)))
        cv2.putText(
            img,
            f"t={history.time_s:6.1f} s",
            (6, 16),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.45,
            (255, 255, 255),
            1,
            cv2.LINE_AA,
        )
        self._writer.write(img)
        self.n_frames += 1
        return img

    def close(self) -> None:
        self._writer.release()

    def __enter__(self) -> VideoWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
