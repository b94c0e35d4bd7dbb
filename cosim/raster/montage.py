"""Pictures of a frame: a colour composite of the ego view and a labelled montage of every
input group, laid out like the paper's Figure 1. Images are BGR uint8 (cv2 order)."""

from __future__ import annotations

import cv2
import numpy as np

from cosim.raster import config as cfg
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.transform import SHIFT_BITS, to_fixed

TITLE_PX = 30
_FONT = cv2.FONT_HERSHEY_SIMPLEX

# BGR colours
_RED, _AMBER, _GREEN, _GREY = (40, 40, 235), (0, 190, 255), (60, 200, 60), (150, 150, 150)
_VEHICLE, _CYCLIST, _PED = (255, 200, 60), (255, 120, 200), (120, 255, 255)


def light_colours(plane: np.ndarray) -> np.ndarray:
    """One lights frame (H, W) -> (H, W, 3) BGR: red, amber, green, grey for unknown/off."""
    out = np.zeros((*plane.shape, 3), dtype=np.uint8)
    out[plane >= cfg.LIGHT_LEVELS["s"]] = _RED
    out[(plane >= cfg.LIGHT_LEVELS["y"]) & (plane < cfg.LIGHT_LEVELS["s"])] = _AMBER
    out[(plane >= cfg.LIGHT_LEVELS["G"]) & (plane < cfg.LIGHT_LEVELS["y"])] = _GREEN
    out[(plane > 0) & (plane < cfg.LIGHT_LEVELS["G"])] = _GREY
    return out


def roadmap_colours(frame: np.ndarray) -> np.ndarray:
    surface, lines, marks = frame[0], frame[1], frame[2]
    out = np.zeros((*surface.shape, 3), dtype=np.uint8)
    out[surface == cfg.ROAD_NON_VEHICLE] = (45, 45, 45)
    out[surface == cfg.ROAD_DRIVABLE] = (75, 75, 75)
    out[marks == cfg.MARK_CROSSWALK] = (140, 140, 140)
    out[lines == cfg.LINE_LANE] = (170, 170, 170)
    out[lines == cfg.LINE_CENTRE] = (0, 200, 230)
    out[lines == cfg.LINE_CURB] = (235, 235, 235)
    out[marks == cfg.MARK_SIGNAL_STOP] = (255, 255, 255)
    out[marks == cfg.MARK_STOP_SIGN] = (30, 30, 255)
    return out


def objects_colours(frames: np.ndarray) -> np.ndarray:
    """Object frames (T, H, W), oldest first -> BGR with older frames dimmer."""
    t = frames.shape[0]
    out = np.zeros((*frames.shape[1:], 3), dtype=np.uint8)
    for k in range(t):
        weight = (k + 1) / t
        for level, colour in (
            (cfg.KIND_LEVELS[1], _VEHICLE),
            (cfg.KIND_LEVELS[2], _CYCLIST),
            (cfg.KIND_LEVELS[3], _PED),
        ):
            out[frames[k] == level] = tuple(int(weight * c) for c in colour)
    return out


def composite(frame: np.ndarray, config: RasterConfig) -> np.ndarray:
    """All groups in one BGR image: map, route, lights (now), objects, trail, ego."""
    ix = ChannelIndex.of(config)
    out = roadmap_colours(frame)
    route = frame[ix.route] > 0
    out[route] = (0.5 * out[route] + 0.5 * np.array([200, 90, 20])).astype(np.uint8)
    lights = light_colours(frame[ix.lights.stop - 1])
    lit = frame[ix.lights.stop - 1] > 0
    out[lit] = lights[lit]
    obj = objects_colours(frame[ix.objects])
    on = obj.any(axis=2)
    out[on] = obj[on]
    out[frame[ix.past_poses] > 0] = (255, 0, 255)
    out[frame[ix.ego_box] > 0] = (0, 0, 255)
    return out


PLAN_BGR = (0, 255, 0)  # the policy's planned waypoints


def draw_plan(img: np.ndarray, plan_px: np.ndarray) -> None:
    """The planned waypoints ((K, 2) raster pixels) as dots on a BGR image."""
    for u, v in to_fixed(np.asarray(plan_px, dtype=float).reshape(-1, 2)):
        cv2.circle(img, (int(u), int(v)), 2 << SHIFT_BITS, PLAN_BGR, -1, cv2.LINE_AA, SHIFT_BITS)


def _grey(plane: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(plane, cv2.COLOR_GRAY2BGR)


def _speed_colours(plane: np.ndarray) -> np.ndarray:
    out = cv2.applyColorMap(plane, cv2.COLORMAP_TURBO)
    out[plane == 0] = 0
    return out


def _titled(img: np.ndarray, title: str) -> np.ndarray:
    h, w = img.shape[:2]
    panel = np.full((h + TITLE_PX, w, 3), 255, dtype=np.uint8)
    panel[TITLE_PX:] = img
    scale = 0.55 if w >= 300 else 0.4
    cv2.putText(panel, title, (6, TITLE_PX - 9), _FONT, scale, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.rectangle(panel, (0, TITLE_PX), (w - 1, h + TITLE_PX - 1), (200, 200, 200), 1)
    return panel


def _lights_history_panel(frame: np.ndarray, ix: ChannelIndex, config: RasterConfig) -> np.ndarray:
    """Every lights frame of T_scene as a labelled thumbnail, oldest first (3 per row)."""
    n = ix.lights.stop - ix.lights.start
    cols = 3
    w = config.width_px // cols
    h = config.height_px // 2 if n > cols else config.height_px
    th = min(h, int(round(w * config.height_px / config.width_px)))
    out = np.zeros((config.height_px, config.width_px, 3), dtype=np.uint8)
    offsets = config.scene_offsets_s()
    for k in range(n):
        r, col = divmod(k, cols)
        if (r + 1) * h > config.height_px:
            break
        thumb = cv2.resize(light_colours(frame[ix.lights.start + k]), (w, th), cv2.INTER_AREA)
        cv2.rectangle(thumb, (0, 0), (w - 1, th - 1), (110, 110, 110), 1)
        cv2.putText(
            thumb, f"{offsets[k]:+.1f} s", (4, 14), _FONT, 0.4, (255, 255, 255), 1, cv2.LINE_AA
        )
        out[r * h : r * h + th, col * w : (col + 1) * w] = thumb
    return out


def _composite_with(
    frame: np.ndarray, config: RasterConfig, plan_px: np.ndarray | None
) -> np.ndarray:
    img = composite(frame, config)
    if plan_px is not None:
        draw_plan(img, plan_px)
    return img


def montage(
    frame: np.ndarray, config: RasterConfig, heading: str = "", plan_px: np.ndarray | None = None
) -> np.ndarray:
    """A labelled 3 x 3 grid of the input groups plus the composite, as one BGR image; plan_px
    ((K, 2) raster pixels): the policy's planned waypoints, drawn on the composite."""
    ix = ChannelIndex.of(config)
    offsets = config.scene_offsets_s()
    span = f"{offsets[0]:+.1f}..{offsets[-1]:+.1f} s"
    trail = np.zeros_like(frame[ix.past_poses])
    trail[frame[ix.past_poses] > 0] = 255
    panels = [
        _titled(roadmap_colours(frame), "(a) roadmap: surface, lines, stops"),
        _titled(light_colours(frame[ix.lights.stop - 1]), "(b) traffic lights, now"),
        _titled(
            _speed_colours(frame[ix.speed_limit]),
            f"(c) speed limit (255={cfg.SPEED_SCALE_MPS:g} m/s)",
        ),
        _titled(_grey(frame[ix.route]), "(d) route"),
        _titled(_grey(frame[ix.ego_box]), "(e) current ego box"),
        _titled(objects_colours(frame[ix.objects]), f"(f) dynamic objects, {span}"),
        _titled(_grey(trail), f"(g) past ego poses, {config.t_pose_s:g} s"),
        _titled(
            _lights_history_panel(frame, ix, config), f"(b) traffic lights over T_scene, {span}"
        ),
        _titled(
            _composite_with(frame, config, plan_px),
            "composite" if plan_px is None else "composite, the plan (green)",
        ),
    ]
    rows = [np.concatenate(panels[r * 3 : r * 3 + 3], axis=1) for r in range(3)]
    grid = np.concatenate(rows, axis=0)
    if not heading:
        return grid
    head = np.full((TITLE_PX + 6, grid.shape[1], 3), 255, dtype=np.uint8)
    cv2.putText(head, heading, (8, TITLE_PX - 6), _FONT, 0.7, (0, 0, 0), 1, cv2.LINE_AA)
    return np.concatenate([head, grid], axis=0)
