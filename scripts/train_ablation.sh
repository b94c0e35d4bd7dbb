#!/usr/bin/env bash
# The paper's model ablation on one budget (docs/ablation.md): a shared plain-imitation warm
# start, then M0..M4 each fine-tuned from it with the same data, steps, batch, seed and
# schedule; only the preset differs. Every stage resumes after an interruption (rerun the
# script); a finished stage (its model.pt present) is skipped.
#
#   bash scripts/train_ablation.sh DATA_DIR [RUNS_DIR]
set -euo pipefail
data="${1:?usage: train_ablation.sh DATA_DIR [RUNS_DIR]}"
runs="${2:-runs/ablation}"
cosim="${COSIM:-.venv/bin/cosim}"
warm_steps="${WARM_STEPS:-1200}"
preset_steps="${PRESET_STEPS:-800}"
# The emphasis of the shipped M4's first stage (docs/training.md), the same for every model.
draws=(--emphasis 3 --junction-emphasis 2 --start-emphasis 3 --interaction-emphasis 3)
common=(--data "$data" --batch 16 --threads 2 --loader-workers 1 --checkpoint-every 50)

stage() {  # stage OUT ARGS...: train unless OUT/model.pt exists, resuming OUT/last.pt
    local out="$1"; shift
    if [[ -f "$out/model.pt" ]]; then echo "done already: $out"; return; fi
    local t0=$SECONDS
    "$cosim" train "$@" --out "$out" "${common[@]}" "${draws[@]}" --resume
    echo "$out: $((SECONDS - t0)) s" | tee -a "$runs/times.txt"
}

mkdir -p "$runs"
stage "$runs/warm_m0" --preset m0 --steps "$warm_steps" --lr 0.001 --seed 0
for preset in m0 m1 m2 m3 m4; do
    stage "$runs/$preset" --preset "$preset" --init "$runs/warm_m0/model.pt" \
        --steps "$preset_steps" --lr 0.0005 --seed 1
done
