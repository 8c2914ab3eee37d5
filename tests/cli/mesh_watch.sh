#!/usr/bin/env bash
# imp mesh --watch: started in the background on a script that imports another file,
# it writes the output, writes it again when the script changes (saved by renaming, as
# editors do) and when the imported file changes, and exits 0 on SIGTERM.
#   mesh_watch.sh IMP
set -euo pipefail
imp=$1
dir=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$dir"' EXIT
printf 'r = 1\n' >"$dir/size.imp"
printf 'import "size.imp"\nsphere(r)\n' >"$dir/main.imp"

"$imp" mesh "$dir/main.imp" -o "$dir/out.obj" --resolution 16 --quiet --watch >"$dir/stdout" 2>"$dir/stderr" &
pid=$!

# Waits until out.obj exists and differs from $1 (its previous content's checksum).
wait_for_new_output() {
  for _ in $(seq 300); do
    if [ -s "$dir/out.obj" ]; then
      sum=$(sha256sum "$dir/out.obj" | cut -d' ' -f1)
      [ "$sum" != "$1" ] && { echo "$sum"; return 0; }
    fi
    kill -0 "$pid" 2>/dev/null || { echo "FAIL: imp mesh --watch exited" >&2; cat "$dir/stderr" >&2; return 1; }
    sleep 0.1
  done
  echo "FAIL: $dir/out.obj was not written again" >&2
  cat "$dir/stderr" >&2
  return 1
}

first=$(wait_for_new_output none)
# Saved the way editors save: a new file renamed over the old one.
printf 'import "size.imp"\nsphere(r) | sphere(r).move(1.5, 0, 0)\n' >"$dir/main.imp.new"
mv "$dir/main.imp.new" "$dir/main.imp"
second=$(wait_for_new_output "$first")
printf 'r = 0.5\n' >"$dir/size.imp"
third=$(wait_for_new_output "$second")
[ "$third" != "$first" ]

kill -TERM "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 0 ] || { echo "FAIL: exit status $status after SIGTERM, not 0" >&2; exit 1; }
writes=$(grep -c '^wrote ' "$dir/stdout")
[ "$writes" -eq 3 ] || { echo "FAIL: $writes writes reported, not 3" >&2; cat "$dir/stdout" >&2; exit 1; }
echo "ok: three writes, exit 0"
