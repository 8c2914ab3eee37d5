#!/usr/bin/env bash
# Installs imp and uses what was installed, in a scratch folder:
#   install_test.sh prefix BUILD   cmake --install BUILD --prefix SCRATCH
#   install_test.sh deb BUILD      cpack -G DEB in BUILD, the package unpacked into SCRATCH
# Then: the installed imp meshes an installed example, the man page reads, the bash
# completion completes, the viewer is there, and imp view serves. For the package, its dependencies
# must name the Debian packages of the libraries imp links.
set -euo pipefail
mode=$1 build=$(realpath "$2")
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "install test ($mode): $*" >&2; exit 1; }

case $mode in
  prefix)
    cmake --install "$build" --prefix "$scratch/root" >/dev/null
    root=$scratch/root ;;
  deb)
    command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null || { echo "no dpkg-dev; skipping"; exit 77; }
    (cd "$build" && cpack -G DEB -B "$scratch/package" >/dev/null) || fail "cpack failed"
    deb=$(ls "$scratch"/package/imp_*.deb) || fail "no .deb was made"
    depends=$(dpkg-deb --field "$deb" Depends)
    for package in libc6 libstdc++6 libtbb12; do
      [[ $depends == *"$package"* ]] || fail "Depends lacks $package: $depends"
    done
    dpkg-deb --extract "$deb" "$scratch/root"
    root=$scratch/root/usr ;;
  *) fail "unknown mode $mode" ;;
esac

imp=$root/bin/imp
[ -x "$imp" ] || fail "no bin/imp"
"$imp" --version | grep -q '^imp ' || fail "imp --version"
# An example from the installed share/imp, meshed in a folder of its own.
(cd "$scratch" && "$imp" mesh "$root/share/imp/examples/hello.imp" -o hello.glb --quiet) || fail "meshing the installed example"
[ -s "$scratch/hello.glb" ] || fail "no hello.glb written"
[ -f "$root/share/imp/examples/lib/parts.imp" ] || fail "examples/lib not installed"
[ -f "$root/share/imp/viewer/index.html" ] && [ -f "$root/share/imp/viewer/vendor/three/build/three.module.js" ] ||
  fail "the viewer, with three.js, is not installed"

# imp view loads its server from the installed lib/imp (cli/live_server.hpp).
find "$root" -path '*/imp/imp_live_server.so' | grep -q . || fail "the preview's server module is not installed"
(cd "$scratch" && exec "$imp" view "$root/share/imp/examples/hello.imp" --port 0 >view.out 2>view.err) &
viewer=$!
for _ in $(seq 100); do
  grep -q '^http://' "$scratch/view.out" 2>/dev/null && break
  kill -0 $viewer 2>/dev/null || break
  sleep 0.1
done
kill $viewer 2>/dev/null || true
wait $viewer 2>/dev/null || true
grep -q '^http://' "$scratch/view.out" || fail "the installed imp view did not serve: $(cat "$scratch/view.err")"

page=$root/share/man/man1/imp.1
[ -f "$page" ] || fail "no man page"
grep -q '^\.SH "EXIT STATUS"' "$page" || fail "the man page has no EXIT STATUS section"
grep -q 'imp mesh' "$page" || fail "the man page does not describe imp mesh"

completion=$root/share/bash-completion/completions/imp
[ -f "$completion" ] || fail "no bash completion"
[ -f "$root/share/zsh/vendor-completions/_imp" ] || fail "no zsh completion"
# What Tab gives after `imp me` and `imp mesh --reso`, with the installed imp.
complete_words() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _imp; echo "${COMPREPLY[*]}"' _ "$completion" "$imp" "$@"
}
[ "$(complete_words me)" = mesh ] || fail "completing 'imp me' gave '$(complete_words me)'"
[ "$(complete_words mesh --reso)" = --resolution ] || fail "completing 'imp mesh --reso' gave '$(complete_words mesh --reso)'"
# The names the completions offer are the ones imp's help lists.
for option in --colormap --color; do
  listed=$("$imp" mesh --help | grep -- "^  $option TEXT" | sed 's/.*  \(.*\)$/\1/; s/Colour by: //; s/,//g; s/ or / /')
  offered=$(complete_words mesh "$option" "")
  [ "$offered" = "$listed" ] || fail "completing $option offers '$offered', imp mesh --help lists '$listed'"
done
echo "install test ($mode): passed"
