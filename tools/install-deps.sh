#!/usr/bin/env bash
# Installs every dependency of raykit from Debian 12 packages. Idempotent; run as root (or
# with sudo available). Packages already present are left as they are.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config     # toolchain
  catch2                                           # tests (Catch2 2.13)
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev # Eigen interop, the CGAL exact oracle
  libembree-dev libtbb-dev libopenmesh-dev         # scenes and mesh loading
  libbenchmark-dev                                 # tools/bench
  clang libclang-rt-14-dev libfuzzer-14-dev        # fuzzing and sanitizers
  libstb-dev libcli11-dev nlohmann-json3-dev       # raykit-cast (PNG, command line, scene files)
  time                                             # /usr/bin/time -v: peak memory in tools/bench/run-scenes.sh
  libglm-dev                                       # tools/bench: the glm::intersectRayTriangle anchor
)

if [ "$(id -u)" -eq 0 ]; then as_root=(); else as_root=(sudo); fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
