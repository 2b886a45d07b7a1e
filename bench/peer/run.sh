#!/usr/bin/env bash
# The peer baseline: builds the Rust side, makes a venv with SciPy, times both in one run.
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=bench/peer/.venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check numpy==2.4.6 scipy==1.17.1
fi
cargo build --quiet --release --example peer
"$venv/bin/python" bench/peer/compare.py
