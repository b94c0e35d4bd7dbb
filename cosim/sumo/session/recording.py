"""Recording a session's traffic for replay, and holding a replay's logged lights.

The FCD file (`--fcd-output`) holds every vehicle's and person's pose at every step, the ego
under its id; FCD carries no sizes, so the vType of every `type` it names is written beside it
(`NAME.vtypes.xml`), and SUMO's SaveTLSStates output logs every light's state at every step
(`NAME.tls.xml`): cosim.sumo.replay reads both from beside the log.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import libsumo

from cosim.sumo.session.signals import SignalControl


def fcd_output_args(fcd_path: Path) -> tuple[str, ...]:
    """SUMO options that write the standard FCD file (every vehicle and person, every step)."""
    return ("--fcd-output", str(fcd_path))


def lights_recording_file(add_path: Path, tls_ids: tuple[str, ...], dest: Path) -> Path:
    """An additional file making SUMO log the state of each light in `tls_ids` every step."""
    events = "".join(
        f'  <timedEvent type="SaveTLSStates" source={quoteattr(t)} dest={quoteattr(str(dest))}/>\n'
        for t in tls_ids
    )
    add_path.write_text(f"<additional>\n{events}</additional>\n")
    return add_path


class LoggedLightsHolder:
    """Shows a replay's logged light states in SUMO: set where they change, frozen between.

    SUMO then runs no program of its own for those lights (`setRedYellowGreenState` holds a
    state until told otherwise), so an actuated light cannot switch away from the log.
    """

    def __init__(self, signals: SignalControl) -> None:
        self.signals = signals
        self.shown: dict[str, str] = {}

    def show(self, states: dict[str, str]) -> None:
        for tls_id, state in states.items():
            if self.shown.get(tls_id) != state:
                self.signals.set_state(tls_id, state)
                self.shown[tls_id] = state


def write_vehicle_types(path: Path) -> Path:
    """Every vType of the running simulation (id, length, width, vClass) as SUMO XML."""
    lines = ["<additional>"]
    for type_id in libsumo.vehicletype.getIDList():
        lines.append(
            f"  <vType id={quoteattr(type_id)}"
            f' length="{libsumo.vehicletype.getLength(type_id):.4f}"'
            f' width="{libsumo.vehicletype.getWidth(type_id):.4f}"'
            f' vClass="{libsumo.vehicletype.getVehicleClass(type_id)}"/>'
        )
    lines.append("</additional>\n")
    path.write_text("\n".join(lines))
    return path
