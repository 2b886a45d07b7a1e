#!/usr/bin/env bash
# The test command of the README: everything a fresh machine needs, then every test.
set -euo pipefail
cd "$(dirname "$0")/.."
# The home page is tested in a real browser: Debian's Chromium, installed when missing (as
# root, or through sudo); or point CHROMIUM at a Chromium of your own.
if [ -z "${CHROMIUM:-}" ] && [ ! -x /usr/bin/chromium ]; then
    sudo=()
    [ "$(id -u)" = 0 ] || sudo=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update
    "${sudo[@]}" apt-get install -y chromium
fi
# The browser test fails instead of skipping when the browser is missing.
export COMPASS_GAIT_REQUIRE_BROWSER=1
cargo test --locked --all-targets
cargo test --locked --doc
