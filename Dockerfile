# Build: the release binary, from the locked dependency set.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src

# The dependencies alone, in a layer that only Cargo.toml and Cargo.lock decide: an edit to
# src/ rebuilds the crate, not its dependencies (tests/ and benches/ are not copied at all).
# Cargo reads every target the manifest names, so each gets a stub source first.
COPY Cargo.toml Cargo.lock ./
COPY scripts/cargo-stubs.sh /usr/local/bin/cargo-stubs
RUN cargo-stubs \
    && cargo build --release --locked --bin compass-gait

# The crate itself. COPY keeps the files' own times, which can be older than the stubs': the
# touch makes cargo rebuild the crate from the real sources.
COPY openapi.yaml ./
COPY src ./src
RUN touch src/lib.rs src/main.rs \
    && cargo build --release --locked --bin compass-gait \
    && strip target/release/compass-gait

# Run: distroless (glibc, no shell, no package manager), as its unprivileged nonroot user
# (uid 65532).
FROM gcr.io/distroless/cc-debian12:nonroot
COPY --from=build /src/target/release/compass-gait /usr/local/bin/compass-gait
# The shutdown grace stays below `docker stop`'s default 10 s timeout, so that the requests in
# flight finish (or are abandoned) and the process exits 0 before a SIGKILL could come. For a
# longer grace, raise the stop timeout with it (`docker run --stop-timeout`, Kubernetes'
# `terminationGracePeriodSeconds`): README, "Container".
ENV COMPASS_GAIT_ADDR=0.0.0.0:8080 \
    COMPASS_GAIT_LOG_FORMAT=json \
    COMPASS_GAIT_SHUTDOWN_GRACE_MS=8000
EXPOSE 8080
USER 65532:65532
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD ["/usr/local/bin/compass-gait", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/compass-gait"]
CMD ["serve"]
