#!/usr/bin/env bash
# Makes a self-signed development certificate for `richmap serve` over TLS, on demand.
# The private key stays on this machine (certs/dev/ is git-ignored); never commit one.
# Usage: certs/make-dev-cert.sh [HOSTNAME]   (default: localhost)
set -euo pipefail
host="${1:-localhost}"
dir="$(cd "$(dirname "$0")" && pwd)/dev"
mkdir -p "$dir"
chmod 700 "$dir"
if [ -f "$dir/server.key" ] && [ -f "$dir/server.crt" ]; then
  echo "certs: $dir/server.crt exists; delete it to make a new one" >&2
  exit 0
fi
openssl req -x509 -newkey rsa:2048 -nodes -sha256 -days 365 \
  -keyout "$dir/server.key" -out "$dir/server.crt" \
  -subj "/CN=$host" -addext "subjectAltName=DNS:$host,DNS:localhost,IP:127.0.0.1" 2>/dev/null
chmod 600 "$dir/server.key"
echo "certs: wrote $dir/server.crt and $dir/server.key (CN=$host, 365 days)"
