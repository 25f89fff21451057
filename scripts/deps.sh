#!/usr/bin/env bash
# Installs the Debian 12 packages crackkit needs (make deps, the first step of make demo / make test).
# Idempotent: asks dpkg first and only runs apt-get when something is missing.
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config
  libopenimageio-dev openimageio-tools libopencv-core-dev libassimp-dev assimp-utils
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libopenmesh-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libjpeg62-turbo-dev libssl-dev
  libbullet-dev
  libglfw3-dev libgl-dev libglew-dev xvfb xauth mesa-utils libosmesa6-dev
  libcli11-dev libgtest-dev libbenchmark-dev
  libimgui-dev
  python3-jsonschema)
# The Khronos glTF Validator (npm "gltf-validator", a library) for the glTF
# checks in make test (tests/gltf/validate.js), into ./node_modules (git-ignored).
gltf_validator() {
  local root
  root=$(cd "$(dirname "$0")/.." && pwd)
  [ -f "$root/node_modules/gltf-validator/package.json" ] && return 0
  if ! command -v npm >/dev/null 2>&1; then
    echo "deps: warning: npm not found: the glTF validator test (tests/gltf) will fail until gltf-validator is installed" >&2
    return 0
  fi
  echo "deps: installing gltf-validator (npm) into $root/node_modules" >&2
  (cd "$root" && npm install --no-save --no-audit --no-fund --loglevel=error gltf-validator >/dev/null) ||
    echo "deps: warning: npm install gltf-validator failed" >&2
}
missing=()
for p in "${pkgs[@]}"; do
  st=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$st" = installed ] && continue
  # python3-jsonschema is scripts/validate-json's validator (the schema tests):
  # a jsonschema 4.x that the python3 on PATH already imports does as well.
  if [ "$p" = python3-jsonschema ] && python3 -c 'import sys, jsonschema; from importlib.metadata import version
sys.exit(int(version("jsonschema").split(".")[0]) != 4)' 2>/dev/null; then continue; fi
  missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  gltf_validator
  exit 0
fi
echo "deps: installing ${#missing[@]} missing package(s): ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then SUDO=sudo; else
    echo "deps: error: not root and these packages are missing: ${missing[*]}" >&2
    echo "deps: run as root: apt-get install -y ${missing[*]}" >&2
    exit 2
  fi
else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
gltf_validator
