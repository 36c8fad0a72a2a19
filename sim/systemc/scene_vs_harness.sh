#!/usr/bin/env bash
# A scene-driven run: the fragment stream of a bundled scene (`brdfsim scene --dump-fragments`)
# through the SystemC pipeline gives, byte for byte, the plain C++ harness's outputs
# (`brdfsim eval --engine rtl`) for the same fragments.
# Usage: scene_vs_harness.sh BRDF_SC_PIPELINE BRDFSIM SCENE_FILE WORKDIR
set -euo pipefail
sc=$1 brdfsim=$2 scene=$3 dir=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir" && mkdir -p "$dir"
"$brdfsim" scene "$scene" --engine golden --out "$dir/render" --dump-fragments "$dir/fragments.txt" > /dev/null
echo "scene_vs_harness: $(wc -l < "$dir/fragments.txt") fragments from $(basename "$scene")"
BRDF_SCENE_FRAGMENTS="$dir/fragments.txt" "$here/fragments_vs_harness.sh" "$sc" "$brdfsim" "$dir/cmp"
