#!/usr/bin/env bash
# Installs the Debian 12 packages vsss-bt needs; skips what is already installed.
# Usage: scripts/install-deps.sh        (uses sudo when not run as root)
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev catch2 libcxxopts-dev
  libtinyxml2-dev libyaml-cpp-dev nlohmann-json3-dev libboost-math-dev
  libosmesa6-dev libstb-dev zlib1g-dev
  liblzma-dev  # vsss stats reads FIRASim frames logs (.csv.xz)
  clang libclang-rt-14-dev  # the libFuzzer targets (docs/INPUT.md#fuzzing), run briefly by CI
  libprotobuf-dev protobuf-compiler python3-protobuf  # app/net: the league's protocols
  chromium  # the report page test screenshots it headless (skips when absent)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
