#!/usr/bin/env bash
# What `import` may read: regular files in the script's folder tree or on $IMP_PATH;
# anything else is refused with a clear error, without reading or echoing it.
#   import_rules.sh IMP
set -uo pipefail
imp=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir -p proj/lib elsewhere
printf 'q = 3\n' >proj/q.imp
printf 'import "../q.imp"\nk = 1\n' >proj/lib/l.imp
printf 'r = 2\n' >elsewhere/o.imp
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# expect STATUS MESSAGE SCRIPT [imp run options]: runs proj/m.imp holding SCRIPT.
expect() {
  local want=$1 message=$2 script=$3 out code
  shift 3
  printf '%b\n' "$script" >proj/m.imp
  out=$(timeout 10 "$imp" run "$@" proj/m.imp 2>&1); code=$?
  [ $code = "$want" ] || fail "'$script': exit $code, expected $want: $out"
  grep -qF -- "$message" <<<"$out" || fail "'$script': expected '$message' in: $out"
}

expect 0 4 'import "lib/l.imp"\nprint(k + q)'          # `..` that stays in the tree
expect 1 "cannot import \`/etc/passwd\`: an absolute path is allowed only with --allow-any-import" 'import "/etc/passwd"'
expect 1 "it is outside the script's folder and the library path" 'import "../elsewhere/o.imp"'
expect 0 2 'import "../elsewhere/o.imp"\nprint(r)' --allow-any-import
IMP_PATH=$work/elsewhere expect 0 2 'import "o.imp"\nprint(r)'
IMP_PATH=$work/elsewhere expect 0 2 'import "../elsewhere/o.imp"\nprint(r)'
ln -s /etc/passwd proj/link.imp
expect 1 "cannot import \`proj/link.imp\`: it is outside" 'import "link.imp"'
out=$(printf 'import "link.imp"\n' | (cd proj && "$imp" run - 2>&1))
grep -q "root:" <<<"$out" && fail "a link out of the tree was read: $out"
expect 1 "cannot import \`proj/lib\`: is a directory" 'import "lib"'
mkfifo proj/fifo
expect 1 "cannot import \`proj/fifo\`: is not a regular file (a device, FIFO or socket)" 'import "fifo"'
expect 1 "cannot import \`/dev/zero\`: is not a regular file" 'import "/dev/zero"' --allow-any-import
truncate -s 65M proj/huge.imp
expect 1 "cannot import \`proj/huge.imp\`: file is too large (over 64 MiB)" 'import "huge.imp"'
printf '\x89PNG\r\n\x1a\nsecret = 1\n' >proj/bin.imp
expect 1 "cannot import \`proj/bin.imp\`: it is not imp source (invalid UTF-8 (byte 0x89))" 'import "bin.imp"'
out=$("$imp" run proj/m.imp 2>&1)
grep -q secret <<<"$out" && fail "the binary file's contents were shown: $out"
printf 'import "c2.imp"\n' >proj/c1.imp
printf 'import "c1.imp"\n' >proj/c2.imp
expect 1 "import cycle: proj/c1.imp -> proj/c2.imp -> proj/c1.imp" 'import "c1.imp"'
for i in $(seq 0 70); do printf 'import "d%d.imp"\n' $((i + 1)) >proj/d$i.imp; done
printf 'deep = 1\n' >proj/d71.imp
expect 1 "imports are nested more than 64 deep" 'import "d0.imp"'

[ $failures = 0 ] && echo "imports follow the rules"
exit $((failures > 0))
