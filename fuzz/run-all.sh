#!/usr/bin/env bash
# Run every fuzz target for SECONDS (default 300) on the stable toolchain, seeded from the
# shared corpus (VIGIL_CORPUS, else ../shared/corpus, else the fixtures in tests/data) and the
# examples. Prints executions and crashes per target.
#   fuzz/run-all.sh [SECONDS] [TARGET...]
set -u
cd "$(dirname "$0")"
secs=${1:-300}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(read_scene read_geojson read_wkt read_pol validate_triangulate ring_ints curves arcs exact_syntax law certify certify_k)
corpus=${VIGIL_CORPUS:-../../shared/corpus}
[ -d "$corpus" ] || corpus=../tests/data
seed() { # target, files...
    local t=$1; shift
    mkdir -p "corpus/$t"
    for f in "$@"; do [ -f "$f" ] && [ "$(stat -c %s "$f")" -lt 20000 ] && cp "$f" "corpus/$t/" ; done
}
seed read_scene ../examples/*.json
seed read_wkt $(ls $corpus/cgshop2025/*.wkt | head -12) $(ls $corpus/floorplans/office/*.wkt | head -3)
seed read_pol $(ls $corpus/agplib/*/*-20-*.pol $corpus/agplib/*/*-40-*.pol 2>/dev/null | head -20)
mkdir -p corpus/read_geojson
printf '{"type":"Polygon","coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]]]}' > corpus/read_geojson/square.geojson
printf '{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[0,0],[4,0],[2,1],[4,4],[0,4]]]}}' > corpus/read_geojson/feature.geojson
mkdir -p corpus/exact_syntax
printf '\005sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)' > corpus/exact_syntax/nested
printf '\0201/3 - (2.5*sqrt(7) - -sqrt(sqrt(2)))/(1 + sqrt(5))' > corpus/exact_syntax/mixed
mkdir -p corpus/law
for f in ../examples/*.json; do { printf '\000\001\002\000\003\004'; cat "$f"; } > "corpus/law/$(basename "$f")"; done
mkdir -p corpus/certify
for f in ../examples/*.json; do { printf '\000\001\002\000\000'; cat "$f"; } > "corpus/certify/$(basename "$f")"; done
mkdir -p corpus/certify_k
for f in ../examples/*.json ../tests/fixtures/intruders/*.json; do { printf '\000\001\002\000'; cat "$f"; } > "corpus/certify_k/$(basename "$f")"; done
mkdir -p corpus/validate_triangulate
for f in corpus/read_wkt/* ; do { printf '\002'; cat "$f"; } > "corpus/validate_triangulate/w-$(basename "$f")"; done
for f in corpus/read_pol/* ; do { printf '\003'; cat "$f"; } > "corpus/validate_triangulate/p-$(basename "$f")"; done
for t in "${targets[@]}"; do
    log="fuzz-$t.log"
    RUSTC_BOOTSTRAP=1 cargo fuzz run "$t" -- -max_total_time="$secs" -max_len=20000 -timeout=10 -rss_limit_mb=2048 > "$log" 2>&1
    status=$?
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
    [ -n "$execs" ] || execs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
    crashes=$(ls "artifacts/$t" 2>/dev/null | wc -l)
    echo "$t: status $status, executions ${execs:-?}, artifacts $crashes"
done
