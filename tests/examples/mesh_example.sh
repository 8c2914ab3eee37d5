#!/usr/bin/env bash
# Meshes one example exactly as its header says a user would (a plain `imp mesh FILE
# -o OUT`, plus any extra options given here), then checks the output with the
# Khronos glTF-Validator and the mesh's topology and crossing reports from --stats.
#   mesh_example.sh IMP EXAMPLE OUT [imp mesh options...]
set -euo pipefail
imp=$1 example=$2 out=$3
shift 3
root="$(cd "$(dirname "$0")/../.." && pwd)"
rm -f "$out"
stats=$("$imp" mesh "$example" -o "$out" --quiet --stats "$@")
echo "$stats"
[ -s "$out" ] || { echo "FAIL: $out was not written" >&2; exit 1; }
# Every example is a closed solid inside its bounds.
grep -q '^topology  *closed manifold' <<<"$stats" || { echo "FAIL: not a closed manifold" >&2; exit 1; }
# The dual mesher resolved every crossing pair of triangles it found.
if grep -q 'crossing pairs left' <<<"$stats"; then echo "FAIL: crossing triangles left" >&2; exit 1; fi
case "$out" in
  *.glb|*.gltf) "$root/scripts/validate-gltf" "$out" ;;
esac
