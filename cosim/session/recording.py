"""Recording a session's traffic for replay: SUMO's own FCD output plus the vTypes it used.

The FCD file (`--fcd-output`) holds every vehicle's and person's pose at every step, the ego
under its id; FCD carries no sizes, so the vType of every `type` it names is written beside it
(`NAME.vtypes.xml`), where cosim.replay looks for it.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import libsumo


def fcd_output_args(fcd_path: Path) -> tuple[str, ...]:
    """SUMO options that write the standard FCD file (every vehicle and person, every step)."""
    return ("--fcd-output", str(fcd_path))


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
