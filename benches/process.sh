#!/usr/bin/env bash
# The whole `vigil triangulate FILE --json` process against a program that only parses and
# runs spade's CDT (examples/raw_spade.rs), on a generated 10^5-vertex star polygon.
#   benches/process.sh [N] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-100000}
runs=${2:-10}
cargo build --release --quiet --bin vigil --example raw_spade --example gen_polygon
f=$(mktemp --suffix=.pol)
./target/release/examples/gen_polygon star "$n" 1 > "$f"
time_of() { # command... -> best wall time in seconds over $runs runs
    local best=999
    for _ in $(seq "$runs"); do
        local s e
        s=$(date +%s.%N)
        "$@" > /dev/null
        e=$(date +%s.%N)
        best=$(echo "$e - $s" | bc -l | awk -v b="$best" '{print ($1 < b) ? $1 : b}')
    done
    echo "$best"
}
v=$(time_of ./target/release/vigil triangulate "$f" --json)
s=$(time_of ./target/release/examples/raw_spade "$f")
echo "n = $n: vigil triangulate --json ${v}s, parse+spade ${s}s, ratio $(echo "$v / $s" | bc -l | cut -c1-4) (best of $runs)"
rm -f "$f"
