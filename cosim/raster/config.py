"""Raster geometry, timing and the channel layout of the ChauffeurNet input frame.

Defaults follow the paper's parameter table: 400 x 400 px at 0.2 m/px, ego at (200, 320),
T_scene = 1.0 s and T_pose = 8.0 s sampled every 0.2 s.

Channel layout of the default 17-channel uint8 frame (CHANNELS, built by channel_names):

  0-2    roadmap, indexed grey levels (see ROAD_* codes)
  3-7    traffic lights at t-0.8, -0.6, -0.4, -0.2, 0 s (oldest first; LIGHT_LEVELS)
  8      speed limit on lane centres: level = 255 * limit / SPEED_SCALE_MPS (clipped to 1..255)
  9      route ahead of the ego (255)
  10     current ego box (255)
  11-15  dynamic objects at t-0.8 ... 0 s (oldest first), level by kind (KIND_LEVELS)
  16     past ego poses over T_pose as a trail of points (255; dimmer where the ego stood, with
         trail_dwell_step), current pose included
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.world.state import TICK_S, UNKNOWN_LIGHT, ActorKind

# ---- roadmap codes (indexed representation: one channel holds several features)
# ch0: surface
ROAD_DRIVABLE = 255  # vehicle lanes and the junction areas between them
ROAD_NON_VEHICLE = 80  # sidewalks, bike lanes and other lanes closed to cars
# ch1: lines
LINE_CURB = 255  # outline of the drivable area (road edges, curbs)
LINE_CENTRE = 192  # left edge of an edge's leftmost car lane (centre line or median)
LINE_LANE = 128  # divider between two car lanes of the same direction
# ch2: markings
MARK_STOP_SIGN = 255  # stop line of a link governed by a stop sign (priority_stop / allway_stop)
MARK_SIGNAL_STOP = 160  # stop line of a signalized link
MARK_CROSSWALK = 96  # pedestrian crossing area

# ---- traffic-light levels by SUMO letter: red brightest, amber middle, green/unknown dark.
LIGHT_LEVELS: dict[str, int] = {
    "r": 255,  # red
    "u": 224,  # red + amber: still stop
    "s": 192,  # stop, then go (right on red)
    "y": 160,  # amber
    "Y": 160,
    "o": 112,  # off, blinking: yield
    "g": 80,  # green, yield to priority traffic
    "G": 64,  # priority green
    "O": 48,  # off, no signal
    UNKNOWN_LIGHT: 48,  # unknown reads like green/off (paper: "darker level for green or unknown")
}
LIGHT_DEFAULT_LEVEL = 48  # any other letter

# ---- speed limit
SPEED_SCALE_MPS = 30.0  # level 255

# ---- dynamic objects: grey level by ActorKind
KIND_LEVELS: dict[int, int] = {
    int(ActorKind.VEHICLE): 255,
    int(ActorKind.CYCLIST): 192,
    int(ActorKind.PEDESTRIAN): 128,
}

EGO_LEVEL = 255
ROUTE_LEVEL = 255
POSE_LEVEL = 255
TRAIL_DWELL_FLOOR_LEVEL = 64  # the dimmest a stand's dots get, when the trail shows dwell
# Consecutive past poses at most this far apart are one stand (0.1 m/s at 0.2 s ticks; a
# twentieth of the default model's 0.4 m pixel, so their dots cover the same pixels).
STAND_STEP_M = 0.02


MAX_RASTER_PX = 4096  # `cosim render --px`'s bound too
MAX_FRAMES = 100  # scene frames (channels) of a frame
MAX_POSES = 10_000


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


_FROM_ZERO = ("t_pose_s", "min_box_m")  # may be 0: no pose trail, no least box size
_KIND_NAMES = {int: "an integer", float: "a number", (int, float): "a number"}
# RasterConfig's number fields: (kind, lower bound, upper bound); the lower bound excluded
# where the value divides or scales (a size, a resolution, a tick), included otherwise (0.0).
_FIELD_BOUNDS: dict[str, tuple[type | tuple[type, ...], float, float]] = {
    "width_px": (int, 0, MAX_RASTER_PX),
    "height_px": (int, 0, MAX_RASTER_PX),
    "m_per_px": ((int, float), 0.0, 10.0),
    "t_scene_s": ((int, float), 0.0, 60.0),
    "t_pose_s": ((int, float), 0.0, 600.0),
    "dt_s": ((int, float), 0.0, 10.0),
    "n_waypoints": (int, 0, 100),
    "line_width_m": ((int, float), 0.0, 100.0),
    "stop_line_width_m": ((int, float), 0.0, 100.0),
    "lane_centre_width_m": ((int, float), 0.0, 100.0),
    "route_width_m": ((int, float), 0.0, 100.0),
    "pose_radius_m": ((int, float), 0.0, 100.0),
    "min_box_m": ((int, float), 0.0, 100.0),
    "tile_px": (int, 0, 1 << 16),
}


@dataclass(frozen=True)
class RasterConfig:
    """Size, resolution, ego placement and sampling of the rasterized view.

    Pixel (u, v) has its centre at integer coordinates and covers [u - 0.5, u + 0.5);
    u grows to the right, v downwards; the view's up axis (-v) is the ego heading plus the
    view rotation.
    """

    width_px: int = 400
    height_px: int = 400
    m_per_px: float = 0.2
    ego_px: tuple[float, float] = (200.0, 320.0)  # (u0, v0)
    t_scene_s: float = 1.0
    t_pose_s: float = 8.0
    dt_s: float = TICK_S  # history sampling: one tick
    n_waypoints: int = 10
    # drawing widths (metres, converted to whole pixels, at least 1)
    line_width_m: float = 0.3  # lane lines, curbs, stop lines
    stop_line_width_m: float = 0.5
    lane_centre_width_m: float = 0.8  # lights and speed-limit lane centres
    route_width_m: float = 1.0
    pose_radius_m: float = 0.3
    min_box_m: float = 0.4  # pedestrians are drawn at least this big (0.22 m is ~1 px)
    # 0: every trail dot at POSE_LEVEL. N > 0: the dots of a stand of k ticks read
    # POSE_LEVEL - N x (k - 1), down to TRAIL_DWELL_FLOOR_LEVEL, so the trail shows how long
    # the ego stood (equal-level dots every tick cannot: where it stands they overlap). A
    # moving ego's trail is the same either way, so weights trained without it fine-tune.
    trail_dwell_step: int = 0
    # False: signals' stop lines are not drawn in the markings, as in the paper's roadmap
    # (lanes, stop signs, crosswalks, curbs); where a signal holds is then read from the lights
    # channel's lane centres alone, and a line cannot stand for a red that is not there.
    signal_stop_lines: bool = True
    static_interp: str = "nearest"  # warp of the pre-rendered map: nearest | linear
    tile_px: int = 2048  # stride of the pre-rendered map tiles

    def __post_init__(self) -> None:
        # A weights file's sidecar is read into this: each value of its kind and within
        # bounds, or a frame of a billion pixels, a zero tick or a text resolution would only
        # show mid-run (an error record, or memory run out)
        for name, (kind, lo, hi) in _FIELD_BOUNDS.items():
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, kind):
                raise ValueError(f"{name}: expected {_KIND_NAMES[kind]}, got {value!r:.40}")
            open_lo = name not in _FROM_ZERO
            above = lo < value if open_lo else lo <= value
            if not (math.isfinite(value) and above and value <= hi):
                bracket = "(" if open_lo else "["
                raise ValueError(
                    f"{name}: expected a number in {bracket}{lo:g}, {hi:g}], got {value!r}"
                )
        if not (
            isinstance(self.ego_px, tuple)
            and len(self.ego_px) == 2
            and all(_is_number(v) and math.isfinite(v) for v in self.ego_px)
        ):
            raise ValueError(f"ego_px: expected two numbers (u0, v0), got {self.ego_px!r:.40}")
        if not isinstance(self.signal_stop_lines, bool):
            raise ValueError(
                f"signal_stop_lines: expected true or false, got {self.signal_stop_lines!r:.40}"
            )
        if not isinstance(self.trail_dwell_step, int) or isinstance(self.trail_dwell_step, bool):
            raise ValueError(
                f"trail_dwell_step: expected an integer, got {self.trail_dwell_step!r:.40}"
            )
        if self.static_interp not in ("nearest", "linear"):
            raise ValueError("static_interp must be 'nearest' or 'linear'")
        if not 1 <= self.n_scene_frames <= MAX_FRAMES or not self.n_pose_points <= MAX_POSES:
            raise ValueError(
                f"t_scene_s / dt_s: expected 1..{MAX_FRAMES} scene frames and at most "
                f"{MAX_POSES} past poses, got {self.t_scene_s} / {self.dt_s} and {self.t_pose_s}"
            )
        if not 0 <= self.trail_dwell_step <= POSE_LEVEL - TRAIL_DWELL_FLOOR_LEVEL:
            raise ValueError(
                f"trail_dwell_step must be within 0..{POSE_LEVEL - TRAIL_DWELL_FLOOR_LEVEL}"
            )

    @property
    def n_scene_frames(self) -> int:
        """Frames over T_scene, current one included (5 for 1.0 s at 0.2 s)."""
        return int(round(self.t_scene_s / self.dt_s))

    @property
    def n_pose_points(self) -> int:
        """Past poses over T_pose plus the current one (41 for 8.0 s at 0.2 s)."""
        return int(round(self.t_pose_s / self.dt_s)) + 1

    def scene_offsets_s(self) -> tuple[float, ...]:
        """Time of each scene frame relative to now, oldest first: (-0.8, ..., 0.0)."""
        n = self.n_scene_frames
        return tuple(-(n - 1 - k) * self.dt_s for k in range(n))

    @property
    def channels(self) -> tuple[str, ...]:
        return channel_names(self)

    @property
    def n_channels(self) -> int:
        return len(self.channels)

    def px(self, metres: float) -> int:
        """A drawing width in whole pixels (at least 1)."""
        return max(1, int(round(metres / self.m_per_px)))

    @property
    def view_radius_m(self) -> float:
        """Radius around the ego that covers the whole view (for culling)."""
        u0, v0 = self.ego_px
        far_u = max(u0, self.width_px - u0)
        far_v = max(v0, self.height_px - v0)
        return math.hypot(far_u, far_v) * self.m_per_px + 1.0

    @property
    def forward_range_m(self) -> float:
        """How far the view reaches ahead of the ego (64 m by default)."""
        return self.ego_px[1] * self.m_per_px


def channel_names(config: RasterConfig) -> tuple[str, ...]:
    n = config.n_scene_frames
    offsets = [f"{t:+.1f}s" for t in config.scene_offsets_s()]
    return (
        ("roadmap_surface", "roadmap_lines", "roadmap_markings")
        + tuple(f"lights_{offsets[k]}" for k in range(n))
        + ("speed_limit", "route", "ego_box")
        + tuple(f"objects_{offsets[k]}" for k in range(n))
        + ("past_poses",)
    )


@dataclass(frozen=True)
class ChannelIndex:
    """Index of each channel group in a frame of a given config."""

    roadmap: slice
    lights: slice
    speed_limit: int
    route: int
    ego_box: int
    objects: slice
    past_poses: int

    @staticmethod
    def of(config: RasterConfig) -> ChannelIndex:
        n = config.n_scene_frames
        return ChannelIndex(
            roadmap=slice(0, 3),
            lights=slice(3, 3 + n),
            speed_limit=3 + n,
            route=4 + n,
            ego_box=5 + n,
            objects=slice(6 + n, 6 + 2 * n),
            past_poses=6 + 2 * n,
        )


CHANNELS: tuple[str, ...] = channel_names(RasterConfig())  # the default 17-channel layout
