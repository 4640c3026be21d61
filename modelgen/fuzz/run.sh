#!/usr/bin/env bash
# Fuzzes the layout parser and the whole generate path (see docs/fuzzing.md).
#
#   modelgen/fuzz/run.sh [SECONDS] [extra libFuzzer flags…]      # default 600 s
#   TARGET=structured modelgen/fuzz/run.sh 300
#
# Targets: `layout` (arbitrary bytes as layout YAML; the default) and
# `structured` (layouts assembled from the format's pieces, which reach the
# derivation and the emitter more often).
#
# cargo-fuzz needs nightly features; on a stable toolchain RUSTC_BOOTSTRAP=1
# unlocks them. Install it once with `cargo install cargo-fuzz`. The corpus in
# corpus/<target>/ is seeded with the shipped layouts and the invalid-layout
# corpus; crashes land in artifacts/<target>/.
#
# The library is safe Rust, so the run skips AddressSanitizer (`-s none`, several
# times the executions per second) but keeps debug assertions and overflow
# checks on (`-a`): a panic, an abort, a stack overflow, a unit slower than
# 30 s or more than 2 GB of memory is a failure.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-600}"
shift || true
target="${TARGET:-layout}"
mkdir -p "corpus/$target"
if [ "$target" = layout ]; then
    cp ../../generated/layouts/*.yaml ../tests/invalid/*.yaml "corpus/$target/"
fi
export RUSTC_BOOTSTRAP=1
exec cargo fuzz run -s none -a "$target" "corpus/$target" -- \
    -max_total_time="$seconds" -max_len=16384 -timeout=30 -rss_limit_mb=2048 \
    -dict=layout.dict -print_final_stats=1 "$@"
