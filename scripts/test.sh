#!/usr/bin/env bash
# The test command of the README: everything a fresh machine needs, then every test.
set -euo pipefail
cd "$(dirname "$0")/.."
# The home page is tested in a real browser: Debian's Chromium (we run as root).
if [ -z "${CHROMIUM:-}" ] && [ ! -x /usr/bin/chromium ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y chromium
fi
cargo test --locked --all-targets
cargo test --locked --doc
