#!/usr/bin/env bash
# Join `cosim datagen` folders into one training folder without copying episodes:
#   scripts/merge_data.sh OUT DATA1 DATA2 ...
# OUT/index.jsonl is the inputs' lines, OUT/episodes/ links to their episode files. Episode
# names must not collide (give each datagen run its own --seed range).
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: $0 OUT DATA1 [DATA2 ...]" >&2
    exit 2
fi
out=$1
shift
if [ -e "$out" ]; then
    echo "$0: $out exists; choose a new folder" >&2
    exit 2
fi
mkdir -p "$out/episodes"
for data in "$@"; do
    if [ ! -f "$data/index.jsonl" ]; then
        echo "$0: $data/index.jsonl not found (expected a cosim datagen folder)" >&2
        rm -rf "$out"
        exit 2
    fi
    for f in "$data"/episodes/*.npz; do
        name=$(basename "$f")
        if [ -e "$out/episodes/$name" ]; then
            echo "$0: episode $name is in two inputs" >&2
            rm -rf "$out"
            exit 2
        fi
        ln -s "$(realpath "$f")" "$out/episodes/$name"
    done
    cat "$data/index.jsonl" >>"$out/index.jsonl"
done
echo "$(wc -l <"$out/index.jsonl") episodes in $out"
