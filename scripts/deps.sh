#!/usr/bin/env bash
# Installs the Debian packages swarmmap needs (idempotent), with apt-get only. The viewer page's npm
# packages (web/package-lock.json) are installed by `npm ci` in the build (the CMake target `web`).
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libfmt-dev libspdlog-dev libcairo2-dev libpng-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbz2-dev libceres-dev zlib1g-dev
  libboost-dev
  jq  # scripts/demo.sh (make run) reads the run's metrics.json and events.jsonl
  chromium
)
# The viewer page is built with Node.js and npm (web/, `npm ci`); a Node.js already installed
# some other way (node on PATH) is used as it is.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
# `make fuzz` (deps.sh fuzz): clang and its libFuzzer runtime.
if [ "${1:-}" = fuzz ]; then
  packages+=(clang libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "deps: missing Debian packages: ${missing[*]}" >&2
  echo "deps: run 'sudo make deps' (or as root) to install them with apt-get" >&2
  exit 2
fi
echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
