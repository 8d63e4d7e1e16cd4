#!/usr/bin/env bash
# Installs the Debian 12 packages richmap builds and tests with, only when one is missing,
# so a second `make run` / `make test` does no network work. Used by the Makefile and docker/.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libboost1.81-dev        # Beast + Asio (header-only parts)
  libopencv-dev           # core/imgproc/calib3d/objdetect in mapping/ (not imgcodecs: it drags in GDAL)
  libeigen3-dev
  nlohmann-json3-dev
  libpng-dev
  libturbojpeg0-dev       # JPEG encode/decode of camera frames, once per frame
  zlib1g-dev              # gzip CARMEN logs, deflate tile diffs
  libssl-dev
  catch2                  # Debian 12 ships Catch2 2.13
  clang libclang-rt-14-dev  # the fuzz targets: libFuzzer, AddressSanitizer and UBSan runtimes (tests/fuzz)
  libaravis-dev libusb-1.0-0-dev  # GigE Vision thermal camera (drivers/thermal); aravis-0.8.pc needs libusb's .pc
  aravis-tools            # arv-fake-gv-camera-0.8: the fake GigE camera the thermal driver's test streams from
  libcairo2-dev           # vector plans, PDF and SVG (server/plan)
  poppler-utils           # pdftoppm / pdftotext: the plan tests measure the printed page
  fonts-dejavu-core       # the plans' text (Cairo finds it through fontconfig)
  curl python3            # the live-device CLI tests query /api/v1 and score trajectories (tests/cli/*.sh)
)
# The console's browser tests: Debian's Chromium driven by playwright-core from npm.
if [ "${RICHMAP_BROWSER_TESTS:-1}" = "1" ]; then
  packages+=(chromium nodejs npm openssl)  # openssl: the browser test makes a throwaway TLS certificate
fi

missing=()
for p in "${packages[@]}"; do
  # node and npm may come from outside Debian (nodesource, nvm); a working one is enough.
  if [ "$p" = nodejs ] && command -v node >/dev/null; then continue; fi
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
install_browser_test_modules() {
  [ "${RICHMAP_BROWSER_TESTS:-1}" = "1" ] || return 0
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/tests/browser"
  [ -d "$dir/node_modules/playwright-core" ] && return 0
  echo "install-deps: npm ci in tests/browser" >&2
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
}

if [ ${#missing[@]} -eq 0 ]; then
  install_browser_test_modules
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_browser_test_modules
