#!/bin/sh
# Writes a stub source (`fn main() {}`) for every target that Cargo.toml names, so that cargo
# can read the manifest and build the dependencies before the real sources are there: the
# Dockerfile's dependency layer. Cargo reads every target of the manifest before it builds
# one, and fails on a missing [[bench]], [[test]] or [[example]] file, so a stub is written at
# each target's `path`, or, for a [[bin]], [[test]], [[bench]] or [[example]] without one, at
# cargo's default path for its name; src/lib.rs and src/main.rs always. Targets added to the
# manifest later get their stubs too. POSIX sh, no awk: it runs in the build image.
#
# Usage: scripts/cargo-stubs.sh [MANIFEST] (default Cargo.toml), from the manifest's folder.
set -eu
manifest=${1:-Cargo.toml}

stub() {
    mkdir -p "$(dirname "$1")"
    echo 'fn main() {}' >"$1"
}

# The target being read: its kind (`lib`, or the folder of its default path), path and name.
kind=""
path=""
name=""
flush() {
    if [ -n "$path" ]; then
        stub "$path"
    elif [ -n "$name" ] && [ "$kind" != lib ]; then
        stub "$kind/$name.rs"
    fi
    path=""
    name=""
}

stub src/lib.rs
stub src/main.rs
while IFS= read -r line || [ -n "$line" ]; do
    # The first quoted string of the line: the value of `path = "..."` or `name = "..."`.
    value=${line#*\"}
    value=${value%%\"*}
    case "$line" in
    "[lib]") flush; kind=lib ;;
    "[[bin]]") flush; kind=src/bin ;;
    "[[test]]") flush; kind=tests ;;
    "[[bench]]") flush; kind=benches ;;
    "[[example]]") flush; kind=examples ;;
    "["*) flush; kind="" ;;
    "path "* | "path="*) [ -z "$kind" ] || path=$value ;;
    "name "* | "name="*) [ -z "$kind" ] || name=$value ;;
    esac
done <"$manifest"
flush
