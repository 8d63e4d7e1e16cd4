# richmap on Debian 12: installs with the same script as `make run`, builds, serves.
# Build from the repository root:  docker build -f docker/Dockerfile -t richmap .
FROM debian:12
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends make ca-certificates openssl && rm -rf /var/lib/apt/lists/*
WORKDIR /opt/richmap
COPY . .
RUN RICHMAP_BROWSER_TESTS=0 bash scripts/install-deps.sh && make compile BUILD_TYPE=Release && rm -rf /var/lib/apt/lists/*
EXPOSE 8080
ENTRYPOINT ["/opt/richmap/build/richmap", "serve", "--webui", "/opt/richmap/webui"]
CMD ["--sim", "warehouse", "--port", "8080"]
