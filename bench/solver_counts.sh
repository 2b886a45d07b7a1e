#!/usr/bin/env bash
# Instructions per call of each terrain bench and its level twin, counted by callgrind
# (examples/solver_counts.rs), and their ratio: the terrain aim (at most 1.2x the level twin)
# in a measure that does not move with the machine's load. Counts are not times (a division
# or a sqrt is one instruction of many cycles), so read them beside criterion's figures.
#
#   bench/solver_counts.sh            every pair
#   BIN=path/to/solver_counts bench/solver_counts.sh   another build's binary (before/after)
#   N=200 bench/solver_counts.sh      iterations per count (default 200)
#
# Each count is (instructions of 2N calls - instructions of N calls) / N: the start-up and
# the set-up of the inputs cancel.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${N:-200}"
if [ -z "${BIN:-}" ]; then
    cargo build --release --locked --quiet --example solver_counts
    BIN=target/release/examples/solver_counts
fi
command -v valgrind >/dev/null || { apt-get update -qq && apt-get install -y -qq valgrind; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
count() { # bench iterations -> total instructions
    local file="$out/cg.$RANDOM"
    valgrind --tool=callgrind --callgrind-out-file="$file" "$BIN" "$1" "$2" >/dev/null 2>&1
    awk '/^summary:/ {print $2}' "$file"
}
per_call() {
    local a b
    a=$(count "$1" "$n")
    b=$(count "$1" "$((2 * n))")
    echo $(( (b - a) / n ))
}
declare -A seen
printf '| terrain bench | instructions | level twin | instructions | ratio |\n'
printf '| --- | ---: | --- | ---: | ---: |\n'
"$BIN" --list | while read -r terrain level; do
    t=$(per_call "$terrain")
    if [ -z "${seen[$level]:-}" ]; then seen[$level]=$(per_call "$level"); fi
    l=${seen[$level]}
    printf '| `%s` | %s | `%s` | %s | %s |\n' "$terrain" "$t" "$level" "$l" \
        "$(awk -v t="$t" -v l="$l" 'BEGIN { printf "%.2f", t / l }')"
done
