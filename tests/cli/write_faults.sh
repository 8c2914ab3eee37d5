#!/usr/bin/env bash
# imp mesh when writing fails or is interrupted: the old output stays whole, no
# temporary is left (but for SIGKILL, which leaves one plainly named .imp-*.tmp), and
# the error names the cause. Also stdout that cannot be written, for every command.
#   write_faults.sh IMP
set -uo pipefail
imp=$(realpath "$1")
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cd "$work"
printf 'sphere(1)\n' >s.imp
printf 'print(1)\nsphere(1)\n' >p.imp
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
# Only the listed names may be in the folder.
expect_entries() {
  local got
  got=$(ls -A | grep -v -e '^s.imp$' -e '^p.imp$' | sort | xargs)
  [ "$got" = "$*" ] || fail "$1..: folder holds '$got', expected '$*'"
}
mesh() { "$imp" mesh s.imp --quiet "$@"; }

"$imp" mesh s.imp -o old.glb --quiet --resolution 16 || fail "first write"
cp old.glb reference.glb

# The file size limit: EFBIG named, exit 1, no SIGXFSZ death, old file intact.
err=$( (ulimit -f 64; mesh -o old.glb) 2>&1); code=$?
[ $code = 1 ] || fail "ulimit -f: exit $code, expected 1"
grep -q "cannot write 'old.glb': File too large (EFBIG" <<<"$err" || fail "ulimit -f: message '$err'"
cmp -s old.glb reference.glb || fail "ulimit -f: the old file changed"
expect_entries old.glb reference.glb

# A missing folder, and a folder in the output's place.
err=$(mesh -o missing/x.glb 2>&1) && fail "missing folder accepted"
grep -q "No such file or directory" <<<"$err" || fail "missing folder: '$err'"
mkdir dir.glb
err=$(mesh -o dir.glb 2>&1) && fail "folder as output accepted"
grep -q "cannot write 'dir.glb': Is a directory" <<<"$err" || fail "folder as output: '$err'"
[ -d dir.glb ] || fail "the folder in the output's place is gone"
rmdir dir.glb
expect_entries old.glb reference.glb

# A read-only folder. Root may write anywhere, so as root imp runs as nobody here.
as_writer() {
  if [ "$(id -u)" = 0 ]; then setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; else "$@"; fi
}
chmod 755 "$work"
mkdir ro && chmod 555 ro
err=$(as_writer "$imp" mesh s.imp --quiet -o ro/x.glb 2>&1) && fail "read-only folder accepted"
grep -q "cannot write 'ro/x.glb': Permission denied" <<<"$err" || fail "read-only folder: '$err'"
[ -z "$(ls -A ro)" ] || fail "read-only folder: something was left in it"
chmod 755 ro && rmdir ro

# Permissions carry over; a read-only file is refused without --force.
chmod 600 old.glb
mesh -o old.glb --resolution 12 || fail "replacing"
[ "$(stat -c %a old.glb)" = 600 ] || fail "mode 600 became $(stat -c %a old.glb)"
cp old.glb reference.glb
chmod 444 old.glb
err=$(mesh -o old.glb 2>&1) && fail "a read-only file was replaced"
grep -q "the file is read-only (--force replaces it)" <<<"$err" || fail "read-only: '$err'"
cmp -s old.glb reference.glb || fail "read-only: the file changed"
mesh -o old.glb --force --resolution 10 || fail "--force"
cmp -s old.glb reference.glb && fail "--force did not replace the file"
[ "$(stat -c %a old.glb)" = 444 ] || fail "--force: mode became $(stat -c %a old.glb)"
chmod 644 old.glb

# The longest name the system allows (NAME_MAX 255).
long=$(printf 'n%.0s' $(seq 251)).glb
mesh -o "$long" --resolution 8 || fail "a 255-character name"
[ -s "$long" ] || fail "the 255-character file is missing"
rm -f "$long"

# A symbolic link at the output is replaced by the file; what it named is untouched.
echo kept >pointed
ln -s pointed link.glb
mesh -o link.glb --resolution 8 || fail "writing over a link"
[ -L link.glb ] && fail "the link is still a link"
[ "$(cat pointed)" = kept ] || fail "the link's target changed"
rm -f link.glb pointed

# Two runs at once on one output: one whole file, never a mix.
mesh -o a.glb --resolution 60 && mesh -o b.glb --resolution 70 || fail "references"
for round in 1 2 3; do
  mesh -o same.glb --resolution 60 & first=$!
  mesh -o same.glb --resolution 70 & second=$!
  wait $first && wait $second || fail "concurrent runs failed"
  cmp -s same.glb a.glb || cmp -s same.glb b.glb || fail "concurrent runs left a mixed file"
done
rm -f a.glb b.glb same.glb reference.glb
expect_entries old.glb

# A signal during the write: the temporary goes (SIGINT, SIGTERM) or stays under a
# plain name (SIGKILL). The write lasts milliseconds, so watch for the temporary and
# signal it then; rounds where the write is missed are run again.
interrupt_mid_write() {
  local signal=$1 tries
  for tries in $(seq 40); do
    # A background job of a script starts with SIGINT ignored: give it back its default.
    env --default-signal=INT "$imp" mesh s.imp -o big.glb --quiet --resolution 320 --force &
    local pid=$! seen=
    while kill -0 $pid 2>/dev/null; do
      if compgen -G '.*tmp*' >/dev/null; then kill -"$signal" $pid; seen=1; break; fi
    done
    wait $pid; local code=$?
    [ -n "$seen" ] && [ $code -gt 128 ] && return 0
    rm -f .imp-*.tmp
  done
  echo "SKIP: never caught imp mid-write for SIG$signal" >&2
  return 1
}
cp old.glb reference.glb
for signal in INT TERM; do
  if interrupt_mid_write $signal; then
    # The signal may land just after the file took its name: then big.glb is whole.
    # Either way no temporary may be left.
    rm -f big.glb
    expect_entries old.glb reference.glb
    cmp -s old.glb reference.glb || fail "SIG$signal: the old file changed"
  fi
  rm -f big.glb
done
if interrupt_mid_write KILL; then
  left=$(ls -A | grep -c '^\.imp-[0-9]*-[0-9]*\.tmp$')
  [ "$left" -le 1 ] || fail "SIGKILL left $left temporaries"
fi
rm -f .imp-*.tmp big.glb

# Standard output that cannot be written is an error, exit 1, for every command.
check_full_stdout() {
  local err code
  err=$("$@" 2>&1 >/dev/full); code=$?
  [ $code = 1 ] || fail "'$*' > /dev/full: exit $code"
  grep -q "imp: error: cannot write standard output" <<<"$err" || fail "'$*' > /dev/full: '$err'"
}
check_full_stdout "$imp" run p.imp
check_full_stdout "$imp" eval -e 1+1
check_full_stdout "$imp" mesh s.imp -o stats.glb --quiet --stats --resolution 8
check_full_stdout "$imp" repl --help
check_full_stdout "$imp" check --help
printf '1+1\n' >input
err=$("$imp" repl <input 2>&1 >/dev/full); code=$?
[ $code = 1 ] || fail "repl > /dev/full: exit $code"

[ $failures = 0 ] && echo "all write faults behave"
exit $((failures > 0))
