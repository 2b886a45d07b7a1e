#!/usr/bin/env bash
# Instructions per call of each terrain bench and its level twin, counted by callgrind
# (examples/solver_counts.rs, the inputs of benches/solver.rs), and their ratio: the terrain
# aim (at most 1.2x the level twin) in a measure that does not move with the machine's load.
# Counts are not times (a division or a sqrt is one instruction of many cycles), so read them
# beside criterion's figures.
#
#   bench/solver_counts.sh                  every pair, this checkout's build
#   BIN=path/to/solver_counts bench/solver_counts.sh   another build's binary (before/after:
#       a worktree at the older commit with this examples/solver_counts.rs and
#       benches/shared/inputs.rs copied in, `cargo build --release --example solver_counts`)
#   N=200 bench/solver_counts.sh            calls per count (default 200)
#
# Each count is (instructions of 2N calls - instructions of N calls) / N: the start-up and
# the set-up of the inputs cancel. The example first checks that the bench's call succeeds.
set -euo pipefail
shopt -s inherit_errexit
if [ -n "${BIN:-}" ]; then BIN="$(realpath "$BIN")"; fi
cd "$(dirname "$0")/.."
n="${N:-200}"
if [ -z "${BIN:-}" ]; then
    cargo build --release --locked --quiet --example solver_counts
    BIN="$PWD/target/release/examples/solver_counts"
fi
if ! command -v valgrind >/dev/null; then
    echo "valgrind is missing: apt-get install valgrind (as root)" >&2
    exit 1
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
count() { # bench calls -> total instructions
    local file="$out/cg.$1.$2"
    file="${file//\//_}"
    file="$out/${file##*/}"
    if ! valgrind --tool=callgrind --callgrind-out-file="$file" "$BIN" "$1" "$2" \
        </dev/null >/dev/null 2>"$file.err"; then
        echo "$1: the run failed:" >&2
        cat "$file.err" >&2
        exit 1
    fi
    local total
    total=$(awk '/^summary:/ {print $2}' "$file")
    if ! [ "${total:-0}" -gt 0 ] 2>/dev/null; then
        echo "$1: no instruction count in $file" >&2
        exit 1
    fi
    echo "$total"
}
per_call() {
    local a b
    a=$(count "$1" "$n")
    b=$(count "$1" "$((2 * n))")
    echo $(( (b - a) / n ))
}
pairs=$("$BIN" --list)
declare -A seen
printf '| terrain bench | instructions | level twin | instructions | ratio |\n'
printf '| --- | ---: | --- | ---: | ---: |\n'
while read -r terrain level; do
    t=$(per_call "$terrain")
    if [ -z "${seen[$level]:-}" ]; then seen[$level]=$(per_call "$level"); fi
    l=${seen[$level]}
    printf '| `%s` | %s | `%s` | %s | %s |\n' "$terrain" "$t" "$level" "$l" \
        "$(awk -v t="$t" -v l="$l" 'BEGIN { printf "%.2f", t / l }')"
done <<< "$pairs"
