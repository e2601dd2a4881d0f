#!/usr/bin/env bash
# Installs the Debian packages swarmmap needs (idempotent). Only apt-get; nothing else is fetched.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libfmt-dev libspdlog-dev libcairo2-dev libpng-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbz2-dev libceres-dev
)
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
