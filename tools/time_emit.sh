#!/usr/bin/env bash
# Whole-process generation time: min and median of N runs of
# `modelgen emit LAYOUT -o FILE`, wall time and user+sys CPU time (the CPU
# time is less sensitive to other load on a shared machine; GNU time counts
# it in 10 ms steps).
#
#   cargo build --release -p modelgen
#   tools/time_emit.sh generated/layouts/upper_limb.yaml [N=9] [BINARY=target/release/modelgen]
set -euo pipefail
layout=${1:?usage: tools/time_emit.sh LAYOUT [RUNS] [BINARY]}
runs=${2:-9}
bin=${3:-${CARGO_TARGET_DIR:-target}/release/modelgen}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for _ in $(seq "$runs"); do
    # Each run writes a new file (write_if_changed would skip an equal one).
    /usr/bin/time -f "%e %U %S" -o "$out/t" "$bin" emit "$layout" -o "$out/m.rs"
    awk '{ printf "%.0f %.0f\n", $1 * 1000, ($2 + $3) * 1000 }' "$out/t" >> "$out/all"
    rm "$out/m.rs"
done
stat() { cut -d' ' -f"$1" "$out/all" | sort -n | awk '{ v[NR] = $1 } END { printf "min %d ms, median %d ms", v[1], v[int((NR + 1) / 2)] }'; }
echo "$layout, $runs runs: wall $(stat 1); user+sys $(stat 2); load $(cut -d' ' -f1-3 /proc/loadavg)"
