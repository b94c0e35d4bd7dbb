"""FastChauffeurNet on ONNX Runtime: the policy's default inference path.

The graph is exported from the loaded weights (agent.inference.FastChauffeurNet, the AgentRNN's
loop unrolled) the first time a process needs it, and cached on disk under a key of the weights'
tensors, the model settings, the code that builds the graph and the torch version, so a changed
weight or a changed exporter never meets a stale graph; a fresh export takes a second or two,
a cached one is read in milliseconds. Cache folder: $COSIM_CACHE_DIR, else
$XDG_CACHE_HOME/cosim, else ~/.cache/cosim (sub-folder onnx/); where none can be written the
graph is kept in memory only. Sessions are kept per (graph, threads) for the process: `cosim
run` builds a policy per variation, and each must not pay the export or the session again.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import warnings
from pathlib import Path

import numpy as np
import torch

from agent.inference import FastChauffeurNet
from agent.model import ChauffeurNet

OPSET = 17
_SOURCES = ("inference.py", "onnx_runtime.py", "model.py")  # what the exported graph depends on
_graphs: dict[str, bytes] = {}
_sessions: dict[tuple[str, int], object] = {}


def cache_dir() -> Path:
    root = os.environ.get("COSIM_CACHE_DIR")
    if root:
        return Path(root) / "onnx"
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "cosim" / "onnx"


def graph_key(model: ChauffeurNet) -> str:
    """Hex digest of everything the exported graph depends on."""
    digest = hashlib.sha256()
    digest.update(f"torch {torch.__version__} opset {OPSET}\n".encode())
    digest.update(json.dumps(model.cfg.to_dict(), sort_keys=True).encode())
    here = Path(__file__).resolve().parent
    for name in _SOURCES:
        digest.update((here / name).read_bytes())
    for name, tensor in sorted(model.state_dict().items()):
        digest.update(name.encode())
        digest.update(tensor.detach().contiguous().cpu().numpy().tobytes())
    return digest.hexdigest()[:32]


def export_graph(model: ChauffeurNet) -> bytes:
    """The ONNX bytes of FastChauffeurNet(model) for a (1, C, H, W) uint8 frame."""
    fast = FastChauffeurNet(model)
    side = model.cfg.input_px
    frame = torch.zeros(1, model.cfg.in_channels, side, side, dtype=torch.uint8)
    buffer = io.BytesIO()
    with torch.no_grad(), warnings.catch_warnings():
        # The TorchScript exporter traces the unrolled loop; its deprecation and tracer notes
        # would only be noise on stderr.
        warnings.simplefilter("ignore")
        torch.onnx.export(
            fast,
            (frame,),
            buffer,
            dynamo=False,
            opset_version=OPSET,
            input_names=["frame"],
            output_names=["waypoints_px", "heading", "speed"],
        )
    return buffer.getvalue()


def cached_graph(model: ChauffeurNet, key: str | None = None) -> tuple[str, bytes]:
    """(key, ONNX bytes): from this process, else the disk cache, else a fresh export."""
    key = key or graph_key(model)
    if key in _graphs:
        return key, _graphs[key]
    path = cache_dir() / f"chauffeurnet-{key}.onnx"
    try:
        graph = path.read_bytes()
    except OSError:
        graph = export_graph(model)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
            tmp.write_bytes(graph)
            tmp.replace(path)  # atomic: parallel workers never read half a file
        except OSError:
            pass  # a read-only home: the graph stays in memory only
    _graphs[key] = graph
    return key, graph


def _session(key: str, graph: bytes, threads: int):
    import onnxruntime as ort

    if (key, threads) not in _sessions:
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        # No spinning between runs: the render and the harness run between two inferences,
        # and a spinning thread would only take their core (or another worker's).
        options.add_session_config_entry("session.intra_op.allow_spinning", "0")
        options.log_severity_level = 3  # errors only: stderr stays for real problems
        _sessions[(key, threads)] = ort.InferenceSession(
            graph, options, providers=["CPUExecutionProvider"]
        )
    return _sessions[(key, threads)]


class OnnxChauffeurNet:
    """frame (C, H, W) uint8 -> waypoints_px (N, 2), heading (N,), speed (N,) float32 numpy:
    the outputs of ChauffeurNet.infer at batch 1 (arg-max), from ONNX Runtime."""

    def __init__(self, model: ChauffeurNet, threads: int, key: str | None = None) -> None:
        self.key, graph = cached_graph(model, key)
        self.threads = threads
        self._session = _session(self.key, graph, threads)

    def __call__(self, frame_u8: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        wp, heading, speed = self._session.run(None, {"frame": frame_u8[None]})
        return wp, heading, speed
