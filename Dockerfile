# syntax=docker/dockerfile:1

# Build: the release binary, from the locked dependency set.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock openapi.yaml ./
COPY src ./src
COPY benches ./benches
COPY tests ./tests
RUN cargo build --release --locked --bin compass-gait \
    && strip target/release/compass-gait

# Run: distroless (glibc, no shell, no package manager), as its unprivileged nonroot user
# (uid 65532).
FROM gcr.io/distroless/cc-debian12:nonroot
COPY --from=build /src/target/release/compass-gait /usr/local/bin/compass-gait
ENV COMPASS_GAIT_ADDR=0.0.0.0:8080 \
    COMPASS_GAIT_LOG_FORMAT=json
EXPOSE 8080
USER 65532:65532
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD ["/usr/local/bin/compass-gait", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/compass-gait"]
CMD ["serve"]
