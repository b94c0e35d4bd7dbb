"""Traffic-light control of a session, validated: SUMO accepts a wrong state silently."""

from __future__ import annotations

import libsumo

from cosim.sumo.session.errors import SessionError
from cosim.world.state import SIGNAL_LETTERS


class SignalControl:
    """Reads and drives the network's traffic lights."""

    def ids(self) -> tuple[str, ...]:
        return tuple(libsumo.trafficlight.getIDList())

    def state(self, tls_id: str) -> str:
        return libsumo.trafficlight.getRedYellowGreenState(tls_id)

    def set_state(self, tls_id: str, state: str) -> None:
        """Freeze a light at `state` (validated: SUMO accepts a wrong one silently)."""
        current = libsumo.trafficlight.getRedYellowGreenState(tls_id)
        if len(state) != len(current) or set(state) - set(SIGNAL_LETTERS):
            raise SessionError(
                f"light {tls_id}: state {state!r} must be {len(current)} letters"
                f" of {SIGNAL_LETTERS}"
            )
        libsumo.trafficlight.setRedYellowGreenState(tls_id, state)

    def resume(self, tls_id: str, program_id: str = "0") -> None:
        libsumo.trafficlight.setProgram(tls_id, program_id)

    def program(self, tls_id: str) -> list:
        """The current program's phases as (duration_s, state) pairs."""
        logic = libsumo.trafficlight.getAllProgramLogics(tls_id)
        program = libsumo.trafficlight.getProgram(tls_id)
        for lg in logic:
            if lg.programID == program:
                return [(p.duration, p.state) for p in lg.phases]
        return [(p.duration, p.state) for p in logic[0].phases]

    def set_program(
        self,
        tls_id: str,
        phases: list[tuple[float, str]],
        offset_s: float = 0.0,
        program_id: str = "cosim",
    ) -> None:
        """Install and run a custom fixed-time program (phase durations and states)."""
        sumo_phases = [libsumo.trafficlight.Phase(d, s) for d, s in phases]
        logic = libsumo.trafficlight.Logic(program_id, 0, 0, sumo_phases)
        libsumo.trafficlight.setProgramLogic(tls_id, logic)
        libsumo.trafficlight.setProgram(tls_id, program_id)
        if offset_s:
            total = sum(d for d, _ in phases)
            t = (offset_s % total) if total > 0 else 0.0
            for i, (d, _) in enumerate(phases):
                if t < d:
                    libsumo.trafficlight.setPhase(tls_id, i)
                    libsumo.trafficlight.setPhaseDuration(tls_id, d - t)
                    break
                t -= d
