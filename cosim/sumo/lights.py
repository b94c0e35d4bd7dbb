"""Traffic-light stress: programs rescaled, shifted, stripped of amber, all-red, blinking, off,
random switches, and a dilemma-zone switch timed on the ego's time to its stop line.

Works through the session's validated light calls; knows nothing of libsumo itself.
"""

from __future__ import annotations

import random

from cosim.scenario.config import LightsConfig
from cosim.sumo.session import Session
from cosim.world.state import TICK_S

DILEMMA_AMBER_S = 3.0
DILEMMA_RED_HOLD_S = 15.0


def _is_amber(state: str) -> bool:
    return "y" in state


def stressed_program(phases: list[tuple[float, str]], cfg: LightsConfig) -> list[tuple[float, str]]:
    """The fixed-time program after scaling, amber changes and all-red insertion."""
    out: list[tuple[float, str]] = []
    for duration, state in phases:
        if _is_amber(state) and cfg.amber_s is not None:
            if cfg.amber_s <= 0:
                continue  # amber removed: green goes straight to red
            duration = cfg.amber_s
        elif not _is_amber(state):
            duration *= cfg.duration_scale
        out.append((max(duration, TICK_S), state))  # a phase lasts one tick at least
        if _is_amber(state) and cfg.all_red_s:
            out.append((cfg.all_red_s, "r" * len(state)))
    if cfg.amber_s == 0 and cfg.all_red_s:
        # No amber phases left to follow: put the all-red after each green instead.
        with_red: list[tuple[float, str]] = []
        for duration, state in out:
            with_red.append((duration, state))
            if any(c in "Gg" for c in state):
                with_red.append((cfg.all_red_s, "r" * len(state)))
        out = with_red
    return out or phases


class LightsController:
    def __init__(self, cfg: LightsConfig, session: Session, seed: int, tick_s: float) -> None:
        self.cfg = cfg
        self.session = session
        self.tick_s = tick_s
        self.rng = random.Random(seed)
        self.ids = [t for t in session.signals.ids() if not cfg.only or t in cfg.only]
        self._programs: dict[str, list[tuple[float, str]]] = {}
        self._dilemma_done: set[str] = set()
        self._held_until: dict[str, float] = {}
        self._amber_until: dict[str, float] = {}

    def start(self) -> None:
        cfg = self.cfg
        for tls in self.ids:
            if cfg.mode != "program":
                letter = {"blinking": "o", "off": "O", "all_red": "r"}[cfg.mode]
                self.session.signals.set_state(tls, letter * len(self.session.signals.state(tls)))
                continue
            program = stressed_program(self.session.signals.program(tls), cfg)
            self._programs[tls] = program
            self.session.signals.set_program(tls, program, offset_s=cfg.offset_s)

    def on_tick(self, time_s: float, tick: int, next_light: tuple[str, float] | None) -> None:
        """Call every tick; next_light is (tls id, the ego's time to its stop line in s)."""
        cfg = self.cfg
        if cfg.mode != "program":
            return
        period = cfg.random_switch_period_s
        if period and tick > 0 and tick % max(int(round(period / self.tick_s)), 1) == 0:
            for tls in self.ids:
                if tls in self._held_until:
                    continue
                program = self._programs[tls]
                self.session.signals.set_program(
                    tls, program, offset_s=self.rng.uniform(0, sum(d for d, _ in program))
                )
        self._dilemma(time_s, next_light)

    def _dilemma(self, time_s: float, next_light: tuple[str, float] | None) -> None:
        d = self.cfg.dilemma
        for tls, until in list(self._amber_until.items()):
            if time_s >= until:
                del self._amber_until[tls]
                self.session.signals.set_state(tls, "r" * len(self.session.signals.state(tls)))
        for tls, until in list(self._held_until.items()):
            if time_s >= until:
                del self._held_until[tls]
                self.session.signals.set_program(tls, self._programs[tls])
        if d is None or next_light is None:
            return
        tls, time_to_line_s = next_light
        if (
            tls in self._dilemma_done
            or tls not in self._programs
            or time_to_line_s > d.time_to_line_s
        ):
            return
        self._dilemma_done.add(tls)
        state = self.session.signals.state(tls)
        if d.state == "y":
            turned = "".join("y" if c in "Gg" else c for c in state)
            self._amber_until[tls] = time_s + DILEMMA_AMBER_S
        else:
            turned = "r" * len(state)
        self.session.signals.set_state(tls, turned)
        self._held_until[tls] = time_s + DILEMMA_AMBER_S + DILEMMA_RED_HOLD_S
