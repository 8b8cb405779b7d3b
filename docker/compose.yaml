# The manager from docker/Dockerfile with its data in a named volume and
# its port on the host's loopback only:
#
#   docker compose -f docker/compose.yaml up -d --build
#   export HAMR_TOKEN=$(docker compose -f docker/compose.yaml exec manager cat /data/hamr-token)
#   hamrctl health; open http://127.0.0.1:8080/
#
# (`docker-compose`, Debian's package, takes the same file and commands.)
#
# Set HAMR_TOKEN in the environment of `docker compose up` to choose the
# token yourself; otherwise the manager writes one to /data/hamr-token at
# its first start and keeps it.
services:
  manager:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: hamr:latest
    environment:
      # Empty (unset on the host) means: the token file in /data.
      HAMR_TOKEN: ${HAMR_TOKEN:-}
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - hamr-data:/data
    restart: unless-stopped
    stop_grace_period: 30s
volumes:
  hamr-data:
