"""ChauffeurNet rasterized inputs and training targets (see docs/raster.md).

Names are loaded on first use so that `cosim.raster.config` can be imported on its own.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "RasterConfig": "cosim.raster.config",
    "ChannelIndex": "cosim.raster.config",
    "raster_from_world": "cosim.raster.transform",
    "Rasterizer": "cosim.raster.rasterizer",
    "history_from_log": "cosim.raster.rasterizer",
    "rasterizer_for_log": "cosim.raster.rasterizer",
    "Targets": "cosim.raster.targets",
    "targets_from_log": "cosim.raster.targets",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'cosim.raster' has no attribute {name!r}")
