#!/usr/bin/env bash
# The whole `vigil triangulate FILE --json` process against a program that only parses and
# runs spade's CDT (examples/raw_spade.rs), on a generated 10^5-vertex star polygon.
#   benches/process.sh [N] [RUNS] [TRIANGULATOR]   (auto: vigil's CDT above 20,000 vertices;
#                                                  spade: force spade's CDT, as below 20,000)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-100000}
runs=${2:-10}
tri=${3:-auto}
cargo build --release --quiet --bin vigil --example raw_spade --example gen_polygon
f=$(mktemp --suffix=.pol)
./target/release/examples/gen_polygon star "$n" 1 > "$f"
time_of() { # command... -> best wall time in seconds over $runs runs
    local best=""
    for _ in $(seq "$runs"); do
        local s e t
        s=$(date +%s%N)
        "$@" > /dev/null
        e=$(date +%s%N)
        t=$((e - s))
        if [ -z "$best" ] || [ "$t" -lt "$best" ]; then best=$t; fi
    done
    echo "$best"
}
v=$(time_of ./target/release/vigil triangulate "$f" --json --triangulator "$tri")
s=$(time_of ./target/release/examples/raw_spade "$f")
awk -v n="$n" -v v="$v" -v s="$s" -v r="$runs" 'BEGIN { printf "n = %d: vigil triangulate --json --triangulator '"$tri"' %.3f s, parse+spade %.3f s, ratio %.2f (best of %d)\n", n, v/1e9, s/1e9, v/s, r }'
rm -f "$f"
