#!/usr/bin/env bash
# The test command of the README: everything a fresh machine needs, then every test.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --locked --all-targets
cargo test --locked --doc
