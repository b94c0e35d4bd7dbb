#!/usr/bin/env bash
# One-time set-up of a fresh checkout: a virtual environment in .venv with cosim installed.
# Safe to re-run; it only installs what is missing.
#
# torch: the CPU build is wanted. Where `pip install torch==2.13.0` serves the CPU wheel (as on
# the project's own machines) nothing needs setting. Elsewhere point pip at a CPU wheel, e.g.
#   TORCH_PIP_ARGS="--index-url <your CPU wheel index>" bash scripts/setup.sh
# or install any torch >= 2.2 into .venv first; it is kept.
set -euo pipefail
cd "$(dirname "$0")/.."
python=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$python" -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check --upgrade pip
if ! .venv/bin/python -c "import torch" >/dev/null 2>&1; then
  # shellcheck disable=SC2086  # TORCH_PIP_ARGS is a list of pip options
  .venv/bin/python -m pip install --quiet --disable-pip-version-check \
    "${TORCH_SPEC:-torch==2.13.0}" ${TORCH_PIP_ARGS:-}
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -e ".[test,ray,gym]"
.venv/bin/python -c "import cosim, gymnasium, libsumo, onnxruntime, torch; print('cosim set up: torch', torch.__version__)"
