"""Training examples from logged expert episodes, rendered on the fly by the ego bridge.

Each example is a (episode, tick) drawn from the usable ticks (a full future of N steps, long
stationary stretches dropped as in the paper), with a random view rotation within +-25 deg,
past-motion dropout (50 %: only the current pose in the past-poses channel) and, for models
trained with perturbations, a synthesized perturbation of the ego's trajectory around the tick
("Synthesizing Perturbations": weight 1/10, collisions and off-road kept). Optionally a share
of the examples shows the light history steady (every lights frame the current one). Drawing is
seeded per (seed, epoch, index), so a run is reproducible whatever the loader's worker count.
"""

from __future__ import annotations

import dataclasses
import math
from collections import Counter
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.utils.data import Dataset

from agent.config import LossConfig
from agent.datagen import read_index
from agent.emphasis import STOPPED_MPS, DrawEmphasis, tick_weights
from agent.lag import draw_lag_ticks, lag_poses
from agent.losses import Targets
from agent.mirror import mirror_example
from agent.perturb import perturb
from cosim.raster.config import ChannelIndex, RasterConfig
from cosim.raster.rasterizer import Rasterizer, rasterizer_for_log
from cosim.raster.targets import targets_from_log
from cosim.world.episode import EpisodeLog, TickRecord
from cosim.world.episode_io import load_episode

MAX_ROTATION_RAD = math.radians(25.0)
PERTURB_FRACTION = 0.5  # of examples, for presets that use perturbations
PERTURB_HALF_SPAN = 10  # ticks before and after the perturbed (current) pose: 2 s each way
UNIFORM = DrawEmphasis()  # the default draw: every usable tick of an episode alike
# Of a long stop, the first seconds are kept (waiting at a red matters): `cosim train
# --keep-stopped-s`. Past T_pose (8 s) the past-poses trail is the current pose alone.
KEEP_STOPPED_S = 3.0


def lights_the_expert_saw(log: EpisodeLog) -> EpisodeLog:
    """A shallow copy of the log whose tick i carries the signal states of tick i + 1.

    SUMO switches its signals at the start of a step and then moves its vehicles, so the
    expert chose its pose at tick i + 1 (the first pose of tick i's target trajectory) already
    seeing tick i + 1's signals: logged as is, it stands at a red in the last frame before the
    green and is rolling in the first green one, and no example shows a standing car under a
    green. The harness's driver sees a signal only after the step that switched it, standing;
    drawn with the states the expert decided on, examples show it what to do then: drive off.
    """
    ticks = [
        dataclasses.replace(tick, lights=nxt.lights)
        for tick, nxt in zip(log.ticks[:-1], log.ticks[1:], strict=True)
    ]
    return dataclasses.replace(log, ticks=ticks + log.ticks[-1:])


def expert_moves_with_sumo(entry: dict[str, Any]) -> bool:
    """Whether an index entry's expert is SUMO's own driver (`expert`; entries made before the
    index recorded the expert were all SUMO's). It moves within the step that switches the
    signals, so its ticks are drawn with the next tick's signals (lights_the_expert_saw). A
    planner driven by the harness (`idm`) chose tick i's trajectory seeing tick i's signals,
    as the learned driver does in closed loop: its ticks are drawn as logged."""
    return entry.get("expert", "expert") == "expert"


# Episodes made before the index named the tracker's lateral law were driven with this one.
LATERAL_LAW_BEFORE_NAMED = "reactive"


def lateral_law_of(entries: list[dict[str, Any]]) -> str | None:
    """The tracker's lateral law that moved the expert in most of these index entries (None
    when SUMO moved it in all): the law the trained driver learned its own motion under."""
    laws = Counter(
        e.get("lateral_law", LATERAL_LAW_BEFORE_NAMED)
        for e in entries
        if not expert_moves_with_sumo(e)
    )
    return laws.most_common(1)[0][0] if laws else None


def usable_ticks(
    log: EpisodeLog, n_future: int, keep_stopped_s: float = KEEP_STOPPED_S
) -> np.ndarray:
    """Ticks with a full future; of a long stop only its first keep_stopped_s and the ticks
    whose future holds the start again are kept (the latter teach when to go on green)."""
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    keep = np.zeros(len(speed), dtype=bool)
    keep[: max(len(speed) - n_future, 0)] = True
    stopped_for = 0
    keep_n = int(round(keep_stopped_s / log.tick_s))
    for i, v in enumerate(speed):
        stopped_for = stopped_for + 1 if v < STOPPED_MPS else 0
        if stopped_for > keep_n and not np.any(speed[i + 1 : i + 1 + n_future] >= STOPPED_MPS):
            keep[i] = False  # a long wait, and the start is more than n_future ticks away
    return np.flatnonzero(keep)


def expert_faulted(entry: dict[str, Any]) -> bool:
    """Whether an index line records a fault of the expert (agent.datagen.EXPERT_FAULTS)."""
    return any(v for v in (entry.get("faults") or {}).values())


def expert_ticks(entry: dict[str, Any]) -> int:
    """An index line's ticks from the handover on (all of them without a learner). A handover
    drawn past the episode's end left it the learner's alone: kept, its draws fell back on
    tick 0, the learner's driving taught as the expert's."""
    return entry["ticks"] - max(entry.get("handover_tick") or 0, 0)


class EpisodeStore:
    """The episodes of one split of a datagen folder, loaded lazily and cached per process."""

    def __init__(
        self,
        data_dir: Path,
        split: str,
        raster: RasterConfig,
        keep_stopped_s: float = KEEP_STOPPED_S,
    ) -> None:
        self.data_dir = Path(data_dir)
        self.raster = raster
        self.keep_stopped_s = keep_stopped_s
        entries = [e for e in read_index(self.data_dir) if e["split"] == split]
        # An expert that collided (its fault), left the road or ran a light is no example.
        self.skipped_faulty = [e["episode"] for e in entries if expert_faulted(e)]
        self.entries = [
            e for e in entries if expert_ticks(e) > raster.n_waypoints + 1 and not expert_faulted(e)
        ]
        if not self.entries:
            raise ValueError(f"{data_dir}: no usable '{split}' episodes in index.jsonl")
        # Every episode stays loaded once drawn (a few MB each): examples are drawn across all.
        self._load = lru_cache(maxsize=None)(self._load_uncached)

    def _load_uncached(self, i: int) -> tuple[EpisodeLog, Rasterizer, np.ndarray]:
        entry = self.entries[i]
        log = load_episode(self.data_dir / entry["file"])
        if expert_moves_with_sumo(entry):
            log = lights_the_expert_saw(log)
        ticks = usable_ticks(log, self.raster.n_waypoints, self.keep_stopped_s)
        ticks = ticks[ticks >= (entry.get("handover_tick") or 0)]  # before it a learner drove
        return log, rasterizer_for_log(log, self.raster), ticks

    def episode(self, i: int) -> tuple[EpisodeLog, Rasterizer, np.ndarray]:
        return self._load(i)

    def __len__(self) -> int:
        return len(self.entries)


def perturbed_log(log: EpisodeLog, tick: int, rng: np.random.Generator) -> EpisodeLog | None:
    """A shallow copy of the log whose ego poses around `tick` follow a synthesized perturbation
    (start and end of the span kept), or None when the span does not fit or the curvature
    filter rejects the draw."""
    lo, hi = tick - PERTURB_HALF_SPAN, tick + PERTURB_HALF_SPAN
    if lo < 0 or hi >= len(log.ticks):
        return None
    span = log.ticks[lo : hi + 1]
    if np.mean([t.ego.speed_mps for t in span]) < 1.0:
        return None  # a perturbation of a standing car is no trajectory
    xy = np.array([t.ego.xy_m for t in span])
    heading = np.array([t.ego.heading_rad for t in span])
    p = perturb(xy, heading, rng, current_index=PERTURB_HALF_SPAN, dt_s=log.tick_s)
    if not p.accepted:
        return None
    ticks: list[TickRecord] = list(log.ticks)
    for k, rec in enumerate(span):
        ego = dataclasses.replace(
            rec.ego,
            xy_m=p.xy_m[k].copy(),
            heading_rad=float(p.heading_rad[k]),
            speed_mps=float(max(p.speed_mps[k], 0.0)),
        )
        ticks[lo + k] = dataclasses.replace(rec, ego=ego)
    return dataclasses.replace(log, ticks=ticks)


def lagged_log(
    log: EpisodeLog, tick: int, horizon: int, rng: np.random.Generator
) -> EpisodeLog | None:
    """A shallow copy of the log whose ego at `tick` and before lags (or leads) the logged one
    along its path, with a future that catches up with the log two horizons later (agent.lag),
    or None where the drawn lag shows no shift or asks for no drivable catch-up."""
    xy = np.array([t.ego.xy_m for t in log.ticks])
    heading = np.array([t.ego.heading_rad for t in log.ticks])
    speed = np.array([t.ego.speed_mps for t in log.ticks])
    lag = lag_poses(xy, heading, speed, tick, draw_lag_ticks(rng), horizon, log.tick_s)
    if lag is None:
        return None
    ticks: list[TickRecord] = list(log.ticks)
    for k in range(len(lag.xy_m)):
        ego = dataclasses.replace(
            ticks[k].ego,
            xy_m=lag.xy_m[k].copy(),
            heading_rad=float(lag.heading_rad[k]),
            speed_mps=float(lag.speed_mps[k]),
        )
        ticks[k] = dataclasses.replace(ticks[k], ego=ego)
    return dataclasses.replace(log, ticks=ticks)


@dataclass(frozen=True)
class ExampleRecipe:
    episode: int
    tick: int
    rotation_rad: float
    past_dropout: bool
    perturbed: bool
    steady_lights: bool = False
    lagged: bool = False
    mirrored: bool = False


def make_example(
    store: EpisodeStore, recipe: ExampleRecipe, loss: LossConfig, rng: np.random.Generator
) -> dict[str, Any]:
    log, rasterizer, _ = store.episode(recipe.episode)
    weight = 1.0
    perturbed = False
    if recipe.perturbed:
        changed = perturbed_log(log, recipe.tick, rng)
        if changed is not None:
            log, weight, perturbed = changed, loss.perturbed_weight, True
    if recipe.lagged and not perturbed:
        # Full weight: the path is the expert's own, only its timing is synthesized.
        log = lagged_log(log, recipe.tick, store.raster.n_waypoints, rng) or log
    frame = rasterizer.render_from_log(log, recipe.tick, recipe.rotation_rad, recipe.past_dropout)
    if recipe.steady_lights:
        hold_lights(frame, ChannelIndex.of(rasterizer.config).lights)
    t = targets_from_log(rasterizer, log, recipe.tick, recipe.rotation_rad)
    example = {
        "inputs": frame,
        "waypoints_px": t.waypoints_px.astype(np.float32),
        "heading_rad": t.heading_rad.astype(np.float32),
        "speed_mps": t.speed_mps.astype(np.float32),
        "ego_box_future": t.ego_box_future,
        "objects_future": t.objects_future,
        "objects_now": t.objects_now,
        "road_mask": t.road_mask,
        "geom_mask": t.geom_mask,
        "weight": np.float32(weight),
        "perturbed": perturbed,
    }
    if recipe.mirrored:
        example = mirror_example(example, rasterizer.config.ego_px[0])
    return example


def hold_lights(frame: np.ndarray, lights: slice) -> None:
    """In place: every lights frame of the history shows the current one, as if the lights
    had held their state for all of T_scene.

    Why: in the expert's data a car standing at a line drives off within a tick or two of the
    switch to green, so a model can learn to drive off on the switch (a history of red and one
    green) rather than on the green, and then stands for good under a green that has held for
    T_scene (measured: benchmarks/green_channels.py). The expert's answer does not depend on how
    long a green or red has shown (it drives off under a green, with its reaction time, and
    stands at a red), so the steady history keeps the example's future right."""
    frame[lights] = frame[lights.stop - 1]


MAX_EPISODE_DRAWS = 1000  # ChauffeurDataset's tries for an episode with a usable tick


class ChauffeurDataset(Dataset):
    """`length` examples per epoch, drawn reproducibly from (seed, epoch, index)."""

    def __init__(
        self,
        store: EpisodeStore,
        loss: LossConfig,
        seed: int,
        length: int,
        augment: bool = True,
        perturb_fraction: float | None = None,
        emphasis: DrawEmphasis = UNIFORM,
        steady_lights_p: float = 0.0,
        lag_p: float = 0.0,
        mirror_p: float = 0.0,
    ) -> None:
        shares = {"steady_lights_p": steady_lights_p, "lag_p": lag_p, "mirror_p": mirror_p}
        for name, share in shares.items():
            if not 0.0 <= share <= 1.0:
                raise ValueError(f"{name} must lie in [0, 1], got {share}")
        self.mirror_p = mirror_p
        self.steady_lights_p = steady_lights_p
        self.lag_p = lag_p
        self.store = store
        self.emphasis = emphasis  # tick_weights' factors; all 1: ticks drawn uniformly
        self._tick_probs: dict[int, np.ndarray] = {}
        self.loss = loss
        self.seed = seed
        self.length = length
        self.augment = augment
        if perturb_fraction is None:
            perturb_fraction = PERTURB_FRACTION if loss.use_perturbation else 0.0
        self.perturb_fraction = perturb_fraction
        self.epoch = 0

    def __len__(self) -> int:
        return self.length

    def recipe(self, index: int, rng: np.random.Generator) -> ExampleRecipe:
        episode = self._draw_episode(rng)
        tick = self._draw_tick(episode, rng)
        rotation = float(rng.uniform(-MAX_ROTATION_RAD, MAX_ROTATION_RAD)) if self.augment else 0.0
        dropout = bool(rng.random() < self.loss.past_dropout_p) if self.augment else False
        perturbed = bool(rng.random() < self.perturb_fraction)
        # drawn only when asked for, so that runs without it keep their draws
        steady = self.augment and self.steady_lights_p > 0 and rng.random() < self.steady_lights_p
        lagged = self.augment and self.lag_p > 0 and rng.random() < self.lag_p
        mirrored = self.augment and self.mirror_p > 0 and rng.random() < self.mirror_p
        return ExampleRecipe(
            episode, tick, rotation, dropout, perturbed, bool(steady), bool(lagged), bool(mirrored)
        )

    def _draw_episode(self, rng: np.random.Generator) -> int:
        """An episode with a usable tick. One without (an ego that stood throughout under a
        short --keep-stopped-s) is drawn again: its tick 0 taught a stand the data left out."""
        for _ in range(MAX_EPISODE_DRAWS):
            episode = int(rng.integers(len(self.store)))
            if len(self.store.episode(episode)[2]):
                return episode
        raise ValueError(
            f"{self.store.data_dir}: no usable tick in {MAX_EPISODE_DRAWS} episodes drawn "
            "(do the egos stand throughout? --keep-stopped-s leaves long stands out)"
        )

    def _draw_tick(self, episode: int, rng: np.random.Generator) -> int:
        log, _, ticks = self.store.episode(episode)
        if self.emphasis.is_uniform():
            return int(ticks[rng.integers(len(ticks))])
        if episode not in self._tick_probs:
            w = tick_weights(log, ticks, self.store.raster.n_waypoints, self.emphasis)
            self._tick_probs[episode] = w / w.sum()
        return int(rng.choice(ticks, p=self._tick_probs[episode]))

    def __getitem__(self, index: int) -> dict[str, Any]:
        rng = np.random.default_rng([self.seed, self.epoch, index])
        return make_example(self.store, self.recipe(index, rng), self.loss, rng)


def collate(
    examples: list[dict[str, Any]],
) -> tuple[torch.Tensor, torch.Tensor, Targets, torch.Tensor]:
    """-> inputs (B, C, H, W) uint8, objects_now (B, H, W), Targets, perturbed (B,) bool."""

    def stack(key: str) -> torch.Tensor:
        return torch.from_numpy(np.stack([e[key] for e in examples]))

    targets = Targets(
        waypoints_px=stack("waypoints_px"),
        heading_rad=stack("heading_rad"),
        speed_mps=stack("speed_mps"),
        ego_box_future=stack("ego_box_future").float(),
        objects_future=stack("objects_future").float(),
        road_mask=stack("road_mask").float(),
        geom_mask=stack("geom_mask").float(),
        weight=stack("weight"),
    )
    perturbed = torch.tensor([bool(e["perturbed"]) for e in examples])
    return stack("inputs"), stack("objects_now"), targets, perturbed
