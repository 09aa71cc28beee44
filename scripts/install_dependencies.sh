#!/usr/bin/env bash
# Installs the Debian packages mhbs needs, only those missing (Debian 12; run as root or with sudo).
# Usage: install_dependencies.sh [extra packages...]   (the sanitizer and fuzz builds add clang's)
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libfmt-dev catch2 libbenchmark-dev librsvg2-bin "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
