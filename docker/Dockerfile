# The HAMR Team Manager image: hamr-manager with the embedded simulator
# (hamr-sim), the robot program (hamr-agent), the terminal client (hamrctl)
# and the web console, on Debian bookworm.
#
#   docker build -f docker/Dockerfile -t hamr .        (from the repository root)
#   docker run -d -p 127.0.0.1:8080:8080 -v hamr-data:/data hamr
#
# The manager listens on 0.0.0.0:8080 inside the container, so every API call
# needs the token: HAMR_TOKEN when set, else /data/hamr-token (written at the
# first start and kept in the volume). The database and every match's files
# live in /data. The same image runs experiment shards on a cluster
# (docs/cluster.md): `hamr-manager run-shard ...` in place of the default
# command's arguments.

# ---- build: compile the four programs (and rcssserver's loopback library) ---
FROM debian:bookworm AS build

# The build packages of scripts/install-deps, less the test, benchmark and
# browser ones (the image builds no tests).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake ninja-build pkg-config \
      libboost-dev libboost-system-dev \
      nlohmann-json3-dev libeigen3-dev \
      libsqlite3-dev libsqlitecpp-dev \
      libspdlog-dev libfmt-dev libcli11-dev \
      zlib1g-dev libexpected-dev \
 && apt-get clean && rm -rf /var/lib/apt/lists/*

COPY . /src
# Parallel compile jobs; two keep a small machine usable (--build-arg JOBS=8).
ARG JOBS=2
RUN cmake -S /src -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DHAMR_BUILD_TESTS=OFF -DHAMR_BUILD_BENCHMARKS=OFF \
 && cmake --build /build -j"${JOBS}" \
      --target hamr-manager hamr-sim hamr-agent hamrctl hamr-loopback-bind \
 && mkdir -p /opt/hamr \
 && cp /build/server/app/hamr-manager /build/sim/match/hamr-sim /build/agent/hamr-agent \
       /build/cli/hamrctl /build/server/rcssserver/libhamr-loopback-bind.so /opt/hamr/ \
 && strip /opt/hamr/* \
 && cp -r /src/web /opt/hamr/web

# ---- runtime: the programs, the console and their shared libraries ---------
FROM debian:bookworm-slim

# The libraries the programs link (libstdc++, libgcc and zlib are in the
# base already) and tini, which forwards signals to the manager and reaps
# the match processes it leaves behind.
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfmt9 libspdlog1.10 libsqlite3-0 tini \
 && apt-get clean && rm -rf /var/lib/apt/lists/*

# The manager finds hamr-sim, hamr-agent and the web root (web/) next to
# its own binary, so /opt/hamr needs no path options; so is
# libhamr-loopback-bind.so, which it preloads into an rcssserver a match
# names (server.kind rcssserver, docs/rcssserver.md). The image ships no
# rcssserver: a user mounts one (-v /opt/rcssserver:/opt/rcssserver:ro),
# and without the library its matches would fail at start.
COPY --from=build /opt/hamr /opt/hamr
ENV PATH=/opt/hamr:$PATH

RUN groupadd --system --gid 10001 hamr \
 && useradd --system --uid 10001 --gid hamr --home-dir /data --shell /usr/sbin/nologin hamr \
 && mkdir -p /data && chown hamr:hamr /data
USER hamr
WORKDIR /data
VOLUME /data
EXPOSE 8080

# GET /api/v1/health needs no token; hamrctl reaches it on loopback.
HEALTHCHECK --interval=10s --timeout=5s --start-period=5s --retries=3 \
  CMD ["hamrctl", "--timeout", "3", "health"]

ENTRYPOINT ["tini", "--", "hamr-manager"]
# The host names a browser or hamrctl on the host uses through a port
# published as 8080 (see docker/compose.yaml); publish another port and
# give --allowed-host for it, e.g. `... hamr --listen 0.0.0.0:8080 --db
# /data/hamr.db --allowed-host localhost:9090`.
CMD ["--listen", "0.0.0.0:8080", "--db", "/data/hamr.db", \
     "--allowed-host", "localhost:8080", "--allowed-host", "127.0.0.1:8080"]
