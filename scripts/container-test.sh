#!/usr/bin/env bash
# The container image, built from the Dockerfile as it is and checked while it runs, offline.
# CI runs this (.ci/run); README "Container" says what it checks.
#
# ******************************************************************************************
# STAND-INS, ONLY FOR OFFLINE CI. This machine reaches no container registry, so the two base
# images the Dockerfile names are made here from Debian bookworm packages, labelled
# `compass-gait.stand-in`, and tagged with the Dockerfile's names:
#   rust:1.95-slim-bookworm                bookworm (mmdebstrap) + gcc, libc6-dev,
#                                          ca-certificates and this machine's Rust 1.95
#                                          toolchain, at the official image's paths
#   gcr.io/distroless/cc-debian12:nonroot  the distroless cc package set, unpacked: no shell,
#                                          no package manager, USER 65532
# They are not those images. Where a registry can be reached, build as the README says,
# `docker build -t compass-gait .`, from the real ones: nothing here is needed for that.
# ******************************************************************************************
#
# Then `podman build --pull=never --network=host --format docker` of the Dockerfile, and the
# checks. Every container runs with --network=host on a free 127.0.0.1 port (this script
# talks to 127.0.0.1 only), every wait is bounded, and the containers are removed on exit.
# Run as root (CI does): podman, runc and mmdebstrap are installed from Debian when missing.
# uidmap, slirp4netns and fuse-overlayfs are not needed: root, host network, native overlay.
# Idempotent: a second run reuses the stand-ins (rebuilt when their recipe or the toolchain
# changes, or with CONTAINER_TEST_REBUILD_STAND_INS=1) and podman's layer cache.
#
# The whole script is one { ... } block, read before it runs: an edit to this file (a checkout)
# while it runs cannot change what it does.
{
set -Eeuo pipefail
cd "$(dirname "$0")/.."

image=localhost/compass-gait:ci
rust_image=docker.io/library/rust:1.95-slim-bookworm
distroless_image=gcr.io/distroless/cc-debian12:nonroot
work="${CARGO_TARGET_DIR:-target}/container-test"
mkdir -p "$work"
work=$(cd "$work" && pwd)
scratch=$(mktemp -d /var/tmp/compass-gait-container.XXXXXX)
containers=()
background=()
# shellcheck disable=SC2329 # the EXIT trap calls it
cleanup() {
    local pid name
    for pid in "${background[@]}"; do kill "$pid" 2>/dev/null || true; done
    for name in "${containers[@]}"; do
        timeout 60 podman rm -f -t 0 "$name" >/dev/null 2>&1 || true
    done
    rm -rf "$scratch"
}
trap cleanup EXIT

# Steps and their timings; checks and their count.
timings=()
step_name=""
step_started=0
now() { date +%s.%N; }
end_step() {
    if [ -n "$step_name" ]; then
        timings+=("$(printf '%8.1f s  %s' "$(echo "$(now) - $step_started" | bc)" "$step_name")")
    fi
    step_name=""
}
step() {
    end_step
    step_name=$1
    step_started=$(now)
# shellcheck disable=SC2154 # $passed is set by the time a command can fail
trap 'fail "line $LINENO: $BASH_COMMAND"' ERR
    printf '\n--> %s\n' "$1"
}
passed=0
ok() {
    passed=$((passed + 1))
    printf '  ok: %s\n' "$*"
}
fail() {
    printf '  FAILED: %s\n' "$*" >&2
    printf 'container: %d passed, 1 failed\n' "$passed"
    exit 1
}
started=$(now)

step "install what is missing (Debian: podman, runc, mmdebstrap, curl, bc, python3-yaml)"
export DEBIAN_FRONTEND=noninteractive
packages=()
for tool in podman runc mmdebstrap curl bc; do
    command -v "$tool" >/dev/null || packages+=("$tool")
done
py=python3
if ! python3 -c 'import yaml' 2>/dev/null; then
    py=/usr/bin/python3
    /usr/bin/python3 -c 'import yaml' 2>/dev/null || packages+=(python3-yaml)
fi
apt_updated=""
apt_update() {
    [ -n "$apt_updated" ] || apt-get update -qq
    apt_updated=yes
}
if [ "${#packages[@]}" -gt 0 ]; then
    echo "installing ${packages[*]}"
    apt_update
    apt-get install -y -qq --no-install-recommends "${packages[@]}" >"$work/apt.log" 2>&1 \
        || { tail -n 30 "$work/apt.log" >&2; fail "apt-get install ${packages[*]}"; }
fi
podman --version

step "containers.conf for this machine"
# No systemd (cgroupfs, file events, no journald logs), hybrid cgroups (crun refuses them:
# runc), and no CAP_SYS_RESOURCE: the containers' ulimits may not exceed the hard limits.
hard_nofile=$(ulimit -Hn)
hard_nproc=$(ulimit -Hu)
nofile=65536
nproc=32768
[ "$hard_nofile" = unlimited ] || [ "$hard_nofile" -ge "$nofile" ] || nofile=$hard_nofile
[ "$hard_nproc" = unlimited ] || [ "$hard_nproc" -ge "$nproc" ] || nproc=$hard_nproc
cat >"$work/containers.conf" <<EOF
# Written by scripts/container-test.sh for this machine.
[containers]
default_ulimits = ["nofile=$nofile:$nofile", "nproc=$nproc:$nproc"]
log_driver = "k8s-file"

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
EOF
export CONTAINERS_CONF="$work/containers.conf"
echo "CONTAINERS_CONF=$CONTAINERS_CONF (nofile $nofile, nproc $nproc)"

# ------------------------------------------------------------------------------------------
# The stand-ins (offline CI only: see the top of this file).

# This machine's Rust toolchain: the stand-in's, so it must be the Dockerfile's 1.95.
sysroot=$(rustc --print sysroot)
rust_version=$("$sysroot/bin/rustc" -V | cut -d' ' -f2)
host_triple=$("$sysroot/bin/rustc" -vV | sed -n 's/^host: //p')
case "$rust_version" in
1.95.*) ;;
*) fail "the rust:1.95 stand-in needs this machine's rustc to be 1.95, not $rust_version" ;;
esac
rustup_bin=$(command -v rustup || true)
[ -z "$rustup_bin" ] || rustup_bin=$(readlink -f "$rustup_bin")

# bookworm with what the official rust:slim image adds (ca-certificates, gcc, libc6-dev) and
# the toolchain at its paths: /usr/local/rustup, /usr/local/cargo, rustup's proxies.
# shellcheck disable=SC2329 # stand_in calls it by name
make_rust_stand_in() {
    local root="$scratch/rust-rootfs"
    local toolchain="$rust_version-$host_triple"
    mmdebstrap --quiet --variant=minbase --include=ca-certificates,gcc,libc6-dev \
        --dpkgopt='path-exclude=/usr/share/doc/*' \
        --dpkgopt='path-include=/usr/share/doc/*/copyright' \
        --dpkgopt='path-exclude=/usr/share/man/*' \
        --dpkgopt='path-exclude=/usr/share/locale/*' \
        bookworm "$root"
    # The host's CA store: the build fetches crates over the host's network, through whatever
    # TLS the host trusts.
    if [ -d /usr/local/share/ca-certificates ]; then
        cp -a /usr/local/share/ca-certificates/. "$root/usr/local/share/ca-certificates/"
    fi
    cp /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/certs/ca-certificates.crt"
    mkdir -p "$root/usr/local/rustup/toolchains/$toolchain" "$root/usr/local/cargo/bin"
    tar -C "$sysroot" --exclude=./share/doc -cf - . \
        | tar -C "$root/usr/local/rustup/toolchains/$toolchain" -xf -
    local tool
    if [ -n "$rustup_bin" ]; then
        cp "$rustup_bin" "$root/usr/local/cargo/bin/rustup"
        printf 'version = "12"\ndefault_toolchain = "%s"\nprofile = "minimal"\n' "$toolchain" \
            >"$root/usr/local/rustup/settings.toml"
        for tool in cargo cargo-clippy cargo-fmt clippy-driver rustc rustdoc rustfmt \
            rust-gdb rust-gdbgui rust-lldb; do
            ln -s rustup "$root/usr/local/cargo/bin/$tool"
        done
    else
        for tool in "$root/usr/local/rustup/toolchains/$toolchain/bin/"*; do
            ln -s "../../rustup/toolchains/$toolchain/bin/${tool##*/}" \
                "$root/usr/local/cargo/bin/${tool##*/}"
        done
    fi
    chmod -R a+w "$root/usr/local/rustup" "$root/usr/local/cargo"
    tar --numeric-owner -C "$root" -cf - . | podman import --quiet \
        --change 'ENV RUSTUP_HOME=/usr/local/rustup' \
        --change 'ENV CARGO_HOME=/usr/local/cargo' \
        --change 'ENV PATH=/usr/local/cargo/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
        --change "ENV RUST_VERSION=$rust_version" \
        --change 'CMD ["bash"]' \
        --change "LABEL compass-gait.stand-in=\"offline CI stand-in for rust:1.95-slim-bookworm, made by scripts/container-test.sh; not the official image\"" \
        --change "LABEL compass-gait.stand-in.recipe=$1" \
        - "$rust_image" >/dev/null
    rm -rf "$root"
}

# The distroless cc package set, unpacked (no maintainer scripts, no dependencies pulled in):
# no shell, no package manager. Users root, nobody and nonroot (65532), as distroless has.
distroless_packages=(base-files netbase tzdata ca-certificates libc6 libgcc-s1 libssl3)
# shellcheck disable=SC2329 # stand_in calls it by name
make_distroless_stand_in() {
    local root="$scratch/distroless-rootfs" debs="$scratch/debs" deb
    mkdir -p "$root" "$debs"
    # apt downloads as its own user, _apt, where it can.
    chmod 755 "$scratch"
    ! id _apt >/dev/null 2>&1 || chown _apt "$debs"
    # This machine's apt, so this machine's release: the image is debian12's.
    grep -qx 'VERSION_CODENAME=bookworm' /etc/os-release \
        || fail "the distroless stand-in is unpacked from this machine's apt, which is not bookworm"
    apt_update
    (cd "$debs" && apt-get download -qq "${distroless_packages[@]}")
    for deb in "$debs"/*.deb; do dpkg-deb -x "$deb" "$root"; done
    # Only the certificates of ca-certificates (its update script needs a shell), as one bundle.
    rm -rf "$root/usr/sbin" "$root/etc/ca-certificates" "$root/usr/share/ca-certificates-"*
    mkdir -p "$root/etc/ssl/certs"
    cat "$root"/usr/share/ca-certificates/mozilla/*.crt >"$root/etc/ssl/certs/ca-certificates.crt"
    find "$root/usr/share/doc" -type f ! -name copyright -delete
    rm -rf "$root/usr/share/man" "$root/usr/share/lintian"
    printf '%s\n' 'root:x:0:0:root:/root:/sbin/nologin' \
        'nobody:x:65534:65534:nobody:/nonexistent:/sbin/nologin' \
        'nonroot:x:65532:65532:nonroot:/home/nonroot:/sbin/nologin' >"$root/etc/passwd"
    printf '%s\n' 'root:x:0:' 'nobody:x:65534:' 'nonroot:x:65532:' >"$root/etc/group"
    printf '%s\n' 'passwd: files' 'group: files' 'hosts: files dns' >"$root/etc/nsswitch.conf"
    mkdir -p "$root/tmp" "$root/root" "$root/home/nonroot"
    chmod 1777 "$root/tmp"
    chmod 700 "$root/root" "$root/home/nonroot"
    chown 65532:65532 "$root/home/nonroot"
    local shell
    for shell in bin/sh usr/bin/sh bin/bash bin/dash usr/bin/dpkg usr/bin/apt; do
        [ ! -e "$root/$shell" ] || fail "the distroless stand-in has /$shell"
    done
    tar --numeric-owner -C "$root" -cf - . | podman import --quiet \
        --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
        --change 'ENV SSL_CERT_FILE=/etc/ssl/certs/ca-certificates.crt' \
        --change 'USER 65532' \
        --change 'WORKDIR /home/nonroot' \
        --change "LABEL compass-gait.stand-in=\"offline CI stand-in for gcr.io/distroless/cc-debian12:nonroot, made by scripts/container-test.sh; not the official image\"" \
        --change "LABEL compass-gait.stand-in.recipe=$1" \
        - "$distroless_image" >/dev/null
    rm -rf "$root" "$debs"
}

# A stand-in is made again only when its recipe (the function above, the toolchain) changed.
stand_in() {
    local name=$1 recipe=$2 have
    have=$(podman image inspect --format '{{index .Labels "compass-gait.stand-in.recipe"}}' \
        "$name" 2>/dev/null || true)
    if [ "$have" = "$recipe" ] && [ -z "${CONTAINER_TEST_REBUILD_STAND_INS:-}" ]; then
        echo "$name: the current stand-in is there (recipe $recipe)"
        return
    fi
    if [ -z "$have" ] && podman image exists "$name"; then
        fail "$name exists and is not this script's stand-in: remove it, or build with it as it is"
    fi
    echo "$name: making the stand-in (recipe $recipe)"
    "make_$3_stand_in" "$recipe"
}
recipe() { { declare -f "make_$1_stand_in"; shift; printf '%s\n' "$@"; } | sha256sum | cut -c1-16; }

step "stand-in $rust_image (bookworm + this machine's Rust $rust_version)"
stand_in "$rust_image" "$(recipe rust "$("$sysroot/bin/rustc" -vV)" "$("$sysroot/bin/cargo" -V)")" rust

step "stand-in $distroless_image (distroless cc packages)"
distroless_versions=$(apt-cache policy "${distroless_packages[@]}" | sed -n 's/^  Candidate: //p')
stand_in "$distroless_image" "$(recipe distroless "${distroless_packages[*]}" "$distroless_versions")" \
    distroless

# ------------------------------------------------------------------------------------------
step "podman build --pull=never --network=host --format docker (the Dockerfile as it is)"
build_log="$work/build.log"
build_started=$(now)
if ! timeout 2400 podman build --pull=never --network=host --format docker \
    --label compass-gait.container-test=ci -t "$image" -f Dockerfile . >"$build_log" 2>&1; then
    tail -n 60 "$build_log" >&2
    fail "podman build (log: $build_log)"
fi
build_seconds=$(printf '%.1f' "$(echo "$(now) - $build_started" | bc)")
grep -E '(STEP [0-9]+/[0-9]+|--> Using cache)' "$build_log" | sed 's/^/  /' || true
cached=$(grep -c -- '--> Using cache' "$build_log" || true)
echo "  built in $build_seconds s ($cached steps from the layer cache)"
size_bytes=$(podman image inspect --format '{{.Size}}' "$image")
size_mb=$(echo "scale=1; $size_bytes / 1000000" | bc)

# ------------------------------------------------------------------------------------------
# Helpers for the checks.
# pm SECONDS ARGS: podman ARGS within SECONDS, without its complaints that it has no systemd to
# run the HEALTHCHECK on a timer (there is none here: `podman healthcheck run` runs the check).
pm() {
    local rc=0 seconds=$1
    shift
    timeout "$seconds" podman "$@" 2>"$work/podman.err" || rc=$?
    grep -v 'unable to get systemd connection' "$work/podman.err" >&2 || true
    return "$rc"
}
free_port() {
    "$py" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
status_of() { curl -s -o /dev/null -w '%{http_code}' --max-time 10 "http://127.0.0.1:$1$2" || true; }
# start NAME PORT PODMAN-ARGS... -- ARGS: runs the image detached on the host network, listening
# on 127.0.0.1:PORT, and waits (at most 30 s) for /healthz.
start() {
    local name=$1 port=$2
    shift 2
    local opts=()
    while [ "$#" -gt 0 ] && [ "$1" != -- ]; do
        opts+=("$1")
        shift
    done
    [ "$#" -eq 0 ] || shift
    containers+=("$name")
    pm 60 run -d --name "$name" --network=host \
        --label compass-gait.container-test=ci "${opts[@]}" \
        -e "COMPASS_GAIT_ADDR=127.0.0.1:$port" "$image" "$@" >/dev/null
    local _
    for _ in $(seq 150); do
        [ "$(status_of "$port" /healthz)" != 200 ] || return 0
        sleep 0.2
    done
    timeout 30 podman logs "$name" >&2 || true
    fail "$name did not answer /healthz on 127.0.0.1:$port within 30 s"
}
pid_of() { podman inspect --format '{{.State.Pid}}' "$1"; }
uid_of() { awk '/^Uid:/ {print $2, $3, $4, $5}' "/proc/$(pid_of "$1")/status"; }
root_mount_options() { awk '$5 == "/" {print $6}' "/proc/$(pid_of "$1")/mountinfo"; }

# ------------------------------------------------------------------------------------------
step "the image as it is: answers, uid, no shell, read-only root"
port=$(free_port)
main="compass-gait-ci-$$-main"
start "$main" "$port" --read-only --
code=$(status_of "$port" /healthz)
[ "$code" = 200 ] || fail "GET /healthz answered $code"
ok "GET /healthz is 200"

# The README's first example, POST /gait, compared as JSON.
"$py" - "$work" <<'EOF'
import json, re, sys
readme = open("README.md", encoding="utf-8").read()
m = re.search(r"```sh\ncurl -s localhost:8080/gait -H 'content-type: application/json' -d '([^']*)'\n```\n```json\n(.*?)\n```", readme, re.S)
if not m:
    sys.exit("README has no POST /gait example")
open(sys.argv[1] + "/gait-request.json", "w").write(m.group(1))
open(sys.argv[1] + "/gait-expected.json", "w").write(m.group(2))
EOF
curl -s --max-time 10 -o "$work/gait-answer.json" -H 'content-type: application/json' \
    -H 'x-request-id: container-test-gait' -d "@$work/gait-request.json" \
    "http://127.0.0.1:$port/gait"
"$py" -c 'import json, sys; a, b = (json.load(open(f)) for f in sys.argv[1:]); sys.exit(a != b)' \
    "$work/gait-answer.json" "$work/gait-expected.json" \
    || fail "POST /gait $(cat "$work/gait-request.json") answered $(cat "$work/gait-answer.json")"
ok "POST /gait $(cat "$work/gait-request.json") answers the README's example exactly"

uids=$(uid_of "$main")
[ "$uids" = "65532 65532 65532 65532" ] || fail "the process runs as uid $uids"
ok "the process runs as uid 65532 (real, effective, saved, fs)"

options=$(root_mount_options "$main")
case "$options" in ro,* | ro) ;; *) fail "with --read-only the root is mounted $options" ;; esac
ok "it serves with --read-only (root mounted $options)"

timeout 120 podman export "$main" | tar -t | sed 's|^\./||; s|/$||' >"$work/files.txt"
paths=$(wc -l <"$work/files.txt")
grep -qx usr/local/bin/compass-gait "$work/files.txt" && [ "$paths" -gt 100 ] \
    || fail "the image's file list ($paths paths) lacks the binary"
for shell in sh bash dash ash busybox dpkg apt apt-get; do
    for dir in bin usr/bin sbin usr/sbin usr/local/bin; do
        ! grep -qx "$dir/$shell" "$work/files.txt" || fail "the image has /$dir/$shell"
    done
done
rc=0
timeout 60 podman run --rm --network=host --entrypoint /bin/sh "$image" -c true >"$work/sh.out" 2>&1 \
    || rc=$?
if [ "$rc" != 127 ] || ! grep -q 'stat /bin/sh: no such file' "$work/sh.out"; then
    fail "running /bin/sh in the image: exit $rc, $(tail -n 1 "$work/sh.out")"
fi
ok "no shell and no package manager among the image's $paths paths; /bin/sh: not found (exit 127)"

step "HEALTHCHECK and the healthcheck subcommand"
healthcheck=$(podman image inspect --format '{{json .HealthCheck}}' "$image")
case "$healthcheck" in
*'"/usr/local/bin/compass-gait","healthcheck"'*) ;;
*) fail "the image has no HEALTHCHECK through the binary: $healthcheck (built without --format docker?)" ;;
esac
for _ in 1 2 3; do
    pm 30 healthcheck run "$main" >/dev/null || fail "podman healthcheck run: unhealthy"
done
ok "podman healthcheck run is healthy (HEALTHCHECK $healthcheck)"
pm 60 run --rm --network=host -e "COMPASS_GAIT_ADDR=127.0.0.1:$port" "$image" healthcheck \
    || fail "the healthcheck subcommand failed against a listening server"
nobody=$(free_port)
rc=0
pm 60 run --rm --network=host -e "COMPASS_GAIT_ADDR=127.0.0.1:$nobody" "$image" healthcheck \
    || rc=$?
[ "$rc" = 1 ] || fail "the healthcheck subcommand exited $rc with nothing listening on $nobody"
ok "the healthcheck subcommand exits 0 against the server and 1 when nothing listens"

step "podman stop with a heavy request in flight"
# The heaviest answer the service gives, the 1000 x 1000 basin grid as CSV (44 MB), to a client
# that reads 16 MB/s: the request lasts about 3 s, of which the computation takes about one.
heavy="/figures/basin?grid=true&resolution=1000"
heavy_url="http://127.0.0.1:$port$heavy"
heavy_curl=(curl -s -H 'accept: text/csv' --limit-rate 16M --max-time 30)
# How long it takes here, uninterrupted: the stop is sent a third of the way in.
heavy_seconds=$("${heavy_curl[@]}" -o "$work/heavy-uninterrupted.csv" -w '%{time_total}' "$heavy_url")
echo "  GET $heavy (CSV, read at 16 MB/s) takes $heavy_seconds s"
[ "$(echo "$heavy_seconds >= 1" | bc)" = 1 ] || fail "GET $heavy is too fast ($heavy_seconds s) to be caught in flight"
stop_timeout=$(podman inspect --format '{{.Config.StopTimeout}}' "$main")
# The client's clock: when curl starts (it is exec'd right after), then its connect and end.
(
    now >"$work/heavy.started"
    exec "${heavy_curl[@]}" -o "$work/heavy.csv" \
        -w '%{http_code} %{time_connect} %{time_total}\n' "$heavy_url" >"$work/heavy.status"
) &
background+=($!)
curl_pid=$!
sleep "$(echo "scale=2; $heavy_seconds / 3" | bc)"
kill -0 "$curl_pid" 2>/dev/null || fail "the heavy request ended before the stop was sent"
stop_sent=$(now)
pm $((stop_timeout + 20)) stop "$main" >/dev/null || fail "podman stop failed"
stop_seconds=$(echo "$(now) - $stop_sent" | bc)
# When the process exited (podman's own clean-up after that can take seconds on a busy machine).
exited=$(podman inspect --format '{{.State.FinishedAt.UnixNano}}' "$main")
exit_seconds=$(echo "scale=3; $exited / 1000000000 - $stop_sent" | bc)
wait "$curl_pid" || true
read -r heavy_code connected answered <"$work/heavy.status"
request_started=$(cat "$work/heavy.started")
exit_code=$(podman inspect --format '{{.State.ExitCode}}' "$main")
[ "$exit_code" = 0 ] || fail "the container exited $exit_code on podman stop"
[ "$(echo "$exit_seconds < $stop_timeout" | bc)" = 1 ] \
    || fail "the process exited $exit_seconds s after podman stop (timeout $stop_timeout s)"
[ "$heavy_code" = 200 ] || fail "the in-flight request got $heavy_code"
rows=$(wc -l <"$work/heavy.csv")
cmp -s "$work/heavy.csv" "$work/heavy-uninterrupted.csv" \
    || fail "the in-flight request's answer ($rows lines) is not the uninterrupted one"
# In flight: connected before the stop was sent, answered in full after it.
in_flight=$(echo "$request_started + $connected < $stop_sent && $stop_sent < $request_started + $answered" | bc)
[ "$in_flight" = 1 ] || fail "the request was not in flight when the stop was sent"
ok "on podman stop the process exits 0 after $(printf '%.1f' "$exit_seconds") s (stop timeout $stop_timeout s; podman stop returned after $(printf '%.1f' "$stop_seconds") s); the request in flight for $(printf '%.2f' "$(echo "$stop_sent - $request_started - $connected" | bc)") s when it was sent completed, 200 and the same $rows lines as uninterrupted, $(printf '%.2f' "$(echo "$request_started + $answered - $stop_sent" | bc)") s after it"

timeout 30 podman logs "$main" >"$work/main.log" 2>&1
"$py" - "$work/main.log" <<'EOF' || fail "the logs (in $work/main.log)"
import json, sys
lines = open(sys.argv[1], encoding="utf-8").read().splitlines()
logs = []
for n, line in enumerate(lines, 1):
    try:
        v = json.loads(line)
    except ValueError:
        sys.exit(f"line {n} is not JSON: {line!r}")
    if not isinstance(v, dict):
        sys.exit(f"line {n} is not a JSON object: {line!r}")
    logs.append(v)
messages = [v.get("message", "") for v in logs]
for wanted in ("listening", "shutting down", "stopped"):
    if not any(m.startswith(wanted) for m in messages):
        sys.exit(f"no {wanted!r} line")
uris = [v["span"]["uri"] for v in logs if isinstance(v.get("span"), dict) and "status" in v]
if any(u.startswith(("/healthz", "/readyz")) for u in uris):
    sys.exit("health checks were logged at INFO")
gait = [v for v in logs if v.get("span", {}).get("request_id") == "container-test-gait"]
if not gait or gait[-1].get("level") != "INFO" or gait[-1].get("status") != 200:
    sys.exit(f"no INFO access line for POST /gait: {gait}")
if any("spans" in v for v in logs):
    sys.exit("a line carries the span twice (span and spans)")
print(f"  ({len(logs)} lines)")
EOF
ok "the logs are JSON lines: one span field, the /gait request at INFO, no health-check lines at INFO"

# ------------------------------------------------------------------------------------------
step "deploy/kubernetes/deployment.yaml against the running image"
"$py" - deploy/kubernetes/deployment.yaml "$work/k8s.env" >"$work/k8s.settings" <<'EOF'
import sys, yaml
doc = yaml.safe_load(open(sys.argv[1], encoding="utf-8"))
pod = doc["spec"]["template"]["spec"]
(c,) = [c for c in pod["containers"] if c["name"] == "compass-gait"]
pod_sc, sc = pod.get("securityContext", {}), c.get("securityContext", {})
merged = {**pod_sc, **sc}
env = {e["name"]: e["value"] for e in c.get("env", []) if "value" in e}
ports = {p.get("name", str(p["containerPort"])): p["containerPort"] for p in c["ports"]}
def port(p):
    return ports[p] if isinstance(p, str) else p
probes = []
for kind in ("startupProbe", "livenessProbe", "readinessProbe"):
    get = c[kind]["httpGet"]
    probes.append(f"{kind}:{get['path']}:{port(get['port'])}")
pre_stop = c.get("lifecycle", {}).get("preStop", {}).get("sleep", {}).get("seconds", 0)
limits = c.get("resources", {}).get("limits", {})
out = {
    "uid": merged.get("runAsUser", ""),
    "gid": merged.get("runAsGroup", merged.get("runAsUser", "")),
    "non_root": str(merged.get("runAsNonRoot", False)).lower(),
    "read_only": str(sc.get("readOnlyRootFilesystem", False)).lower(),
    "no_escalation": str(sc.get("allowPrivilegeEscalation", True) is False).lower(),
    "drop": ",".join(sc.get("capabilities", {}).get("drop", [])),
    "grace_s": pod.get("terminationGracePeriodSeconds", 30),
    "pre_stop_s": pre_stop,
    "addr": env.get("COMPASS_GAIT_ADDR", ""),
    "shutdown_grace_ms": env.get("COMPASS_GAIT_SHUTDOWN_GRACE_MS", ""),
    "container_ports": " ".join(str(p) for p in ports.values()),
    "probes": " ".join(probes),
    "args": " ".join(c.get("args", [])),
    "memory": limits.get("memory", ""),
    "cpus": limits.get("cpu", ""),
}
for k, v in out.items():
    print(f"{k}={v}")
with open(sys.argv[2], "w", encoding="utf-8") as f:
    f.writelines(f"{k}={v}\n" for k, v in env.items() if k != "COMPASS_GAIT_ADDR")
EOF
declare -A k8s
while IFS='=' read -r key value; do k8s[$key]=$value; done <"$work/k8s.settings"
mapfile -t k8s_env <"$work/k8s.env"
image_user=$(podman image inspect --format '{{.Config.User}}' "$image")
image_addr=$(podman image inspect --format '{{range .Config.Env}}{{println .}}{{end}}' "$image" \
    | sed -n 's/^COMPASS_GAIT_ADDR=//p')
image_grace_ms=$(podman image inspect --format '{{range .Config.Env}}{{println .}}{{end}}' "$image" \
    | sed -n 's/^COMPASS_GAIT_SHUTDOWN_GRACE_MS=//p')
exposed=$(podman image inspect --format '{{range $p, $_ := .Config.ExposedPorts}}{{$p}}{{end}}' "$image")
[ "${k8s[non_root]}" = true ] && [ "${k8s[uid]}" != 0 ] && [ "${image_user%%:*}" = "${k8s[uid]}" ] \
    || fail "runAsUser ${k8s[uid]} (runAsNonRoot ${k8s[non_root]}) is not the image's USER $image_user"
ok "runAsNonRoot and runAsUser ${k8s[uid]}: the image's USER $image_user"
manifest_port=${k8s[addr]##*:}
[ "$manifest_port" = "${image_addr##*:}" ] && [ "${k8s[container_ports]}" = "$manifest_port" ] \
    && [ "$exposed" = "$manifest_port/tcp" ] \
    || fail "containerPort ${k8s[container_ports]}, COMPASS_GAIT_ADDR ${k8s[addr]}, the image's $image_addr and EXPOSE $exposed differ"
ok "containerPort ${k8s[container_ports]} is the port of COMPASS_GAIT_ADDR (${k8s[addr]}) and the image's ($image_addr, EXPOSE $exposed)"
[ -n "${k8s[shutdown_grace_ms]}" ] \
    && [ "${k8s[shutdown_grace_ms]}" -lt $(((k8s[grace_s] - k8s[pre_stop_s]) * 1000)) ] \
    || fail "COMPASS_GAIT_SHUTDOWN_GRACE_MS ${k8s[shutdown_grace_ms]} is not below terminationGracePeriodSeconds ${k8s[grace_s]} minus the preStop pause ${k8s[pre_stop_s]} s"
ok "COMPASS_GAIT_SHUTDOWN_GRACE_MS ${k8s[shutdown_grace_ms]} < (terminationGracePeriodSeconds ${k8s[grace_s]} - preStop ${k8s[pre_stop_s]} s) · 1000"
default_stop_timeout=10
[ -n "$image_grace_ms" ] && [ "$image_grace_ms" -lt $((default_stop_timeout * 1000)) ] \
    || fail "the image's COMPASS_GAIT_SHUTDOWN_GRACE_MS ($image_grace_ms) is not below docker stop's default ${default_stop_timeout} s"
ok "the image's COMPASS_GAIT_SHUTDOWN_GRACE_MS $image_grace_ms < docker stop's default $default_stop_timeout s"

# The container as the kubelet would run it: the manifest's uid, root filesystem, privileges,
# limits, env and args (only the address differs: the host network, a free loopback port).
k8s_security=()
[ "${k8s[read_only]}" != true ] || k8s_security+=(--read-only)
[ "${k8s[no_escalation]}" != true ] || k8s_security+=(--security-opt=no-new-privileges)
[ "${k8s[drop]}" != ALL ] || k8s_security+=(--cap-drop=ALL)
k8s_opts=(--user "${k8s[uid]}:${k8s[gid]}" "${k8s_security[@]}")
case "${k8s[memory]}" in *Mi) k8s_opts+=(--memory "${k8s[memory]%Mi}m") ;; *Gi) k8s_opts+=(--memory "${k8s[memory]%Gi}g") ;; esac
case "${k8s[cpus]}" in *m) k8s_opts+=(--cpus "$(echo "scale=3; ${k8s[cpus]%m} / 1000" | bc)") ;; ?*) k8s_opts+=(--cpus "${k8s[cpus]}") ;; esac
for e in "${k8s_env[@]}"; do k8s_opts+=(-e "$e"); done
k8s_port=$(free_port)
pod="compass-gait-ci-$$-k8s"
# shellcheck disable=SC2086 # the manifest's args, one word each
start "$pod" "$k8s_port" "${k8s_opts[@]}" -- ${k8s[args]}
echo "  podman run ${k8s_opts[*]} $image ${k8s[args]}"
[ "$(uid_of "$pod")" = "${k8s[uid]} ${k8s[uid]} ${k8s[uid]} ${k8s[uid]}" ] || fail "the pod's process runs as $(uid_of "$pod")"
options=$(root_mount_options "$pod")
if [ "${k8s[read_only]}" = true ]; then
    case "$options" in ro,* | ro) ;; *) fail "readOnlyRootFilesystem, but the root is mounted $options" ;; esac
fi
ok "it runs as the manifest says: uid ${k8s[uid]}, root filesystem ${options%%,*}, ${k8s_security[*]}"
for probe in ${k8s[probes]}; do
    IFS=: read -r kind path probe_port <<<"$probe"
    [ "$probe_port" = "$manifest_port" ] || fail "$kind's port $probe_port is not the one served ($manifest_port)"
    code=$(status_of "$k8s_port" "$path")
    [ "$code" = 200 ] || fail "$kind GET $path answered $code"
    ok "$kind GET $path on port $probe_port (here 127.0.0.1:$k8s_port) is 200"
done
# The memory cgroup's limit and peak: cgroup v1 (this machine's), or v2.
cgroup=$(awk -F: '$2 == "memory" {print $3}' "/proc/$(pid_of "$pod")/cgroup")
if [ -n "$cgroup" ]; then
    limit_file=/sys/fs/cgroup/memory$cgroup/memory.limit_in_bytes
    peak_file=/sys/fs/cgroup/memory$cgroup/memory.max_usage_in_bytes
else
    cgroup=$(awk -F: '$1 == 0 {print $3}' "/proc/$(pid_of "$pod")/cgroup")
    limit_file=/sys/fs/cgroup$cgroup/memory.max
    peak_file=/sys/fs/cgroup$cgroup/memory.peak
fi
limit=$(cat "$limit_file")
[ "$limit" = $((${k8s[memory]%Mi} << 20)) ] || fail "the memory limit in force is $limit bytes, not ${k8s[memory]}"
code=$(curl -s -o /dev/null -w '%{http_code}' --max-time 30 -H 'accept: text/csv' "http://127.0.0.1:$k8s_port$heavy")
[ "$code" = 200 ] || fail "GET $heavy within the manifest's limits answered $code"
peak=$(cat "$peak_file")
[ "$peak" -lt "$limit" ] || fail "the memory use reached the limit ($peak of $limit bytes)"
ok "GET $heavy (CSV) is 200 within the manifest's limits (cpu ${k8s[cpus]}, memory ${k8s[memory]}: the cgroup's limit $((limit >> 20)) MiB, the peak use $((peak >> 20)) MiB)"
stop_sent=$(now)
pod_stop_timeout=$((k8s[grace_s] - k8s[pre_stop_s]))
pm $((k8s[grace_s] + 20)) stop -t "$pod_stop_timeout" "$pod" >/dev/null || fail "podman stop failed"
exited=$(podman inspect --format '{{.State.FinishedAt.UnixNano}}' "$pod")
exit_seconds=$(echo "scale=3; $exited / 1000000000 - $stop_sent" | bc)
exit_code=$(podman inspect --format '{{.State.ExitCode}}' "$pod")
[ "$exit_code" = 0 ] && [ "$(echo "$exit_seconds < $pod_stop_timeout" | bc)" = 1 ] \
    || fail "the pod's container exited $exit_code, $exit_seconds s after podman stop -t $pod_stop_timeout"
ok "stopped with the pod's time after preStop ($pod_stop_timeout s): exit 0 after $(printf '%.1f' "$exit_seconds") s"

# ------------------------------------------------------------------------------------------
end_step
[ "$(echo "$size_mb < 100" | bc)" = 1 ] || fail "the image is $size_mb MB"
ok "the image is $size_mb MB"
printf '\nimage %s: %s MB (%s bytes); built in %s s\n' "$image" "$size_mb" "$size_bytes" "$build_seconds"
printf 'steps:\n'
printf '  %s\n' "${timings[@]}"
printf '%8.1f s  in all\n' "$(echo "$(now) - $started" | bc)"
printf 'container: %d passed, 0 failed\n' "$passed"
exit 0
}
