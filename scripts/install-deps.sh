#!/usr/bin/env bash
# Installs the Debian 12 packages richmap builds and tests with, only when one is missing,
# so a second `make run` / `make test` does no network work. Used by the Makefile and docker/.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libboost1.81-dev        # Beast + Asio (header-only parts)
  libopencv-dev           # core/imgproc/calib3d/objdetect in mapping/, imgcodecs in tools
  libeigen3-dev
  nlohmann-json3-dev
  libpng-dev
  libturbojpeg0-dev       # JPEG encode/decode of camera frames, once per frame
  zlib1g-dev              # gzip CARMEN logs, deflate tile diffs
  libssl-dev
  catch2                  # Debian 12 ships Catch2 2.13
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
