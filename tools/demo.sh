#!/usr/bin/env bash
# The main job: installs the dependencies, builds raykit and renders the demo scene
# (tools/demo/scene.json: a CGAL demo elephant, a sphere, a checkered ground plane, a star
# polygon, two lights with shadows) with raykit-cast and the exact kernel into
# ${BUILD_DIR:-build}/demo.png, printing the tool's summary (triangles, rays, time, rays/s).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
bash "$root/tools/install-deps.sh"
bash "$root/tools/build.sh"
"$build_dir/tools/raykit-cast/raykit-cast" --scene "$root/tools/demo/scene.json" \
  --size 800x600 --kernel exact -o "$build_dir/demo.png"
echo "demo: wrote $build_dir/demo.png"
