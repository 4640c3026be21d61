#!/usr/bin/env bash
# Runtime peer comparison (issue #4, not run by CI): Pinocchio 4.1 (C++, g++ -O3
# -march=native, ../shared/peer-bench) on the serial upper limb exported by
# `modelgen urdf`, then the criterion runtime benchmark of the emitted code and
# its in-repo numeric references, one after the other on this machine; writes
# the medians and ratios to tests/peer/RUNTIME.md.
#
# usage: tests/peer/run_peer_bench.sh
#   VENV=DIR      Python venv with pin==4.1.0 (created by the kit's build.sh if missing;
#                 default target/peer-bench/venv; e.g. VENV=/tmp/pinvenv)
#   CALLS=N       Pinocchio calls per round (default 1000000)
#   ROUNDS=N      Pinocchio rounds (default 5)
#   PEER_KIT=DIR  the kit (default ../shared/peer-bench beside the repository)
#   OUT=FILE      the report (default tests/peer/RUNTIME.md)
#   SOURCE_REV=…  what the report names as the measured source (default `git describe --always --dirty`)
#   NATIVE=1      build the criterion half with RUSTFLAGS="-C target-cpu=native" (in
#                 target/native, so the normal build cache survives), the same ISA
#                 as Pinocchio's -march=native; default: rustc's baseline x86-64
#   RUN_PREFIX=…  how the two timed programs are started; default as root
#                 `nice -n -20 taskset -c <last core>` (this VM is shared: other
#                 processes then barely preempt the benchmarks), else nothing
# The Pinocchio build (3-4 min) is reused from target/peer-bench/ when it is
# newer than the kit's bench.cpp and build.sh. The whole run takes ~8 min
# (plus 3-4 min for the Pinocchio build and ~4 min to compile the benchmark the first time).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cd "$repo"
kit=$(cd "${PEER_KIT:-$repo/../shared/peer-bench}" && pwd)
work="$repo/target/peer-bench"
venv=${VENV:-$work/venv}
calls=${CALLS:-1000000}
rounds=${ROUNDS:-5}
out=${OUT:-$repo/tests/peer/RUNTIME.md}
if [ -z "${RUN_PREFIX+set}" ]; then
  if [ "$(id -u)" = 0 ] && command -v taskset >/dev/null; then
    RUN_PREFIX="nice -n -20 taskset -c $(( $(nproc) - 1 ))"
  else
    RUN_PREFIX=""
  fi
fi
mkdir -p "$work"
started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
source_rev=${SOURCE_REV:-$(git -C "$repo" describe --always --dirty 2>/dev/null || echo unknown)}
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

# 1. The peer benchmark, built once.
bench="$work/pinocchio-bench"
if [ -x "$bench" ] && [ "$bench" -nt "$kit/bench.cpp" ] && [ "$bench" -nt "$kit/build.sh" ]; then
  echo "== reusing $bench"
else
  if [ -x "$venv/bin/python" ] && ! "$venv/bin/python" -c 'import cmeel, os, sys; p = os.path.join(os.path.dirname(cmeel.__path__[0]), "cmeel.prefix", "include"); sys.exit(not (os.path.isdir(p + "/eigen3") and os.path.isdir(p + "/urdfdom_headers")))'; then
    # An existing venv with only the `pin` wheel: add the header packages build.sh installs.
    echo "== adding the Eigen and urdfdom headers to $venv"
    "$venv/bin/pip" install -q cmeel-eigen==3.4.1 cmeel-urdfdom-headers==3.0.0
  fi
  echo "== building the Pinocchio benchmark (3-4 min)"
  (cd "$work" && bash "$kit/build.sh" "$venv")
fi

# 2. Our robot as URDF (the frames of the 18 named points included).
cargo build --release -q -p modelgen
urdf="$work/upper_limb_serial.urdf"
target/release/modelgen urdf generated/layouts/upper_limb_serial.yaml --size large -o "$urdf"

# 3. Pinocchio on it, and on nothing else.
echo "== $RUN_PREFIX $bench $urdf $calls $rounds 1000"
$RUN_PREFIX "$bench" "$urdf" "$calls" "$rounds" 1000 | tee "$work/pinocchio.txt"

# 4. The emitted code and the numeric references (criterion), results in a fresh folder.
if [ "${NATIVE:-0}" = 1 ]; then
  export RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR="$repo/target/native"
fi
rm -rf "$work/criterion"
cargo bench -q -p modelgen-generated --bench runtime --no-run   # compile first, at normal priority
echo "== CRITERION_HOME=$work/criterion $RUN_PREFIX cargo bench -p modelgen-generated --bench runtime"
CRITERION_HOME="$work/criterion" $RUN_PREFIX cargo bench -q -p modelgen-generated --bench runtime 2>&1 | tee "$work/criterion.txt"

# 5. Pinocchio again: its figures are the medians over the rounds of both runs, which
#    bracket the criterion run in time (this VM's speed drifts with the other vCPU's load).
echo "== $RUN_PREFIX $bench $urdf $calls $rounds 1000   (again, after criterion)"
$RUN_PREFIX "$bench" "$urdf" "$calls" "$rounds" 1000 | tee "$work/pinocchio-after.txt"

# 6. The report.
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
python3 tests/peer/runtime_table.py \
  --pinocchio "$work/pinocchio.txt" --pinocchio "$work/pinocchio-after.txt" \
  --criterion "$work/criterion" \
  --criterion-log "$work/criterion.txt" \
  --modelgen target/release/modelgen \
  --started "$started" \
  --load "$load_before" --load-after "$load_after" \
  --calls "$calls" --rounds "$rounds" \
  --prefix "$RUN_PREFIX" \
  --source "$source_rev" \
  --invocation "${NATIVE:+NATIVE=$NATIVE }${VENV:+VENV=$VENV }${PEER_KIT:+PEER_KIT=$PEER_KIT }tests/peer/run_peer_bench.sh" \
  --out "$out"
echo "== wrote $out"
