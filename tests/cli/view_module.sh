#!/usr/bin/env bash
# imp view's server is a module that only imp view loads (cli/live_server.hpp): other
# commands load none of cpp-httplib's libraries, and without the module imp view
# says what is missing and exits 1 rather than crashing.
#   view_module.sh IMP
set -uo pipefail
imp=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

printf 'sphere(1)\n' >"$work/s.imp"
loaded=$(LD_DEBUG=files "$imp" mesh "$work/s.imp" -o "$work/s.glb" --quiet --resolution 8 2>&1 |
  grep -o -e 'libcpp-httplib[^ ]*' -e 'libssl[^ ]*' -e 'libcrypto[^ ]*' | sort -u | xargs)
[ -z "$loaded" ] || fail "imp mesh loaded $loaded"
[ -f "$work/s.glb" ] || fail "imp mesh wrote no file"

# A copy of the program with no module beside it (and none in a lib/imp above it).
mkdir -p "$work/bin"
cp "$imp" "$work/bin/imp"
err=$(timeout 20 "$work/bin/imp" view "$work/s.imp" --port 0 2>&1 >/dev/null); code=$?
[ $code = 1 ] || fail "imp view without its module: exit $code, expected 1"
grep -q "cannot load the preview's server (imp_live_server.so beside the program or in lib/imp): it is missing" \
  <<<"$err" || fail "imp view without its module: message '$err'"

((failures == 0)) && echo "all checks passed"
exit $((failures > 0))
