# syntax=docker/dockerfile:1
# disph job server image: a Debian 12 build stage with the -dev packages, a slim runtime stage with
# only the shared libraries the programs load (deploy/check_dockerfile.py checks that list against
# `ldd build/disphd`) and the Python packages the snapshot previews import (docs/server.md, Previews).
# Build from the repository root:  docker build -f deploy/Dockerfile -t disph .
# Pin the bases by digest for a release (debian:bookworm@sha256:...).

FROM debian:bookworm AS build
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config \
      libeigen3-dev nlohmann-json3-dev libhdf5-dev libmuparser-dev libcli11-dev libvalijson-dev \
      libsqlite3-dev libboost-dev libssl-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDISPH_BUILD_TESTS=OFF \
 && cmake --build build -j "$(nproc)" --target disphd disph-run disphctl \
 && install -D -m 0755 -t /opt/disph/bin build/disphd build/disph-run build/disphctl \
 && install -D -m 0644 -t /opt/disph/share/schemas schemas/scenario.schema.json schemas/openapi.json \
 && install -D -m 0644 -t /opt/disph/share/schemas/examples schemas/examples/*.json \
 && install -D -m 0644 deploy/disphd.example.json /opt/disph/etc/disphd.json

FROM debian:bookworm-slim AS runtime
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libstdc++6 libgcc-s1 libgomp1 libhdf5-103-1 libsqlite3-0 libssl3 libmuparser2v5 \
      python3-matplotlib python3-scipy python3-h5py \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --user-group --home-dir /var/lib/disph --create-home disph
COPY --from=build /opt/disph /opt/disph
# Mount your own config (with your token hashes) over /etc/disph/disphd.json.
COPY --from=build /opt/disph/etc/disphd.json /etc/disph/disphd.json
ENV PATH=/opt/disph/bin:$PATH
USER 10001:10001
WORKDIR /var/lib/disph
VOLUME ["/var/lib/disph"]
EXPOSE 8080
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=5s --retries=3 \
  CMD ["/opt/disph/bin/disphctl", "--url", "http://127.0.0.1:8080", "--retries", "1", "--timeout", "5", "health"]
ENTRYPOINT ["/opt/disph/bin/disphd"]
CMD ["--config", "/etc/disph/disphd.json", "--listen", "0.0.0.0:8080", "--data", "/var/lib/disph"]
