#!/usr/bin/env bash
# The library as others use it: installs a release build into a temporary prefix and builds and runs
# examples/consumer against it (find_package(omnitopo), nothing from the source tree, none of our warning
# flags in its compile lines); then makes the Debian package with cpack, installs it with dpkg (as root) and
# runs the installed `omnitopo` and the example against /usr.
# Environment: JOBS (default 2), KEEP_PACKAGE=1 leaves the package installed (CI machines are thrown away).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs="${JOBS:-2}"
build=build/package
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bash ci/install_deps.sh
echo "package: release build in ${build}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DOMNITOPO_CHECKED=OFF -DOMNITOPO_TESTS=OFF -DOMNITOPO_BENCH=OFF \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$build" -j "$jobs"

# The consumer example against a prefix: configure, build, run, and read its compile lines.
consumer() {
  local prefix="$1" dir="$2"
  cmake -S examples/consumer -B "$dir" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    >"$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
  cmake --build "$dir" -j "$jobs"
  if grep -E -- '-W(all|extra|conversion|shadow|pedantic|error)|-fsanitize|OMNITOPO_CHECKED' "$dir/compile_commands.json"; then
    echo "package: omnitopo's own build flags leak into a consumer's compile lines (above)" >&2
    exit 1
  fi
  if grep -F -- "$root" "$dir/compile_commands.json" | grep -v -F -- "$root/examples/consumer" | grep -v -F -- "$root/$dir"; then
    echo "package: a consumer's compile lines point into the source tree (above)" >&2
    exit 1
  fi
  "$dir/consumer"
}

prefix="$work/prefix"
echo "package: install into ${prefix}"
cmake --install "$build" --prefix "$prefix" >/dev/null
consumer "$prefix" "$work/consumer-prefix"

echo "package: cpack -G DEB"
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/omnitopo_*.deb)
dpkg-deb --info "$deb" | sed -n '/Package:/,/Description:/p'
dpkg -i "$deb" >/dev/null || { apt-get install -y -f -qq >/dev/null && dpkg -i "$deb" >/dev/null; }
echo "package: installed $(dpkg-query -W -f='${Package} ${Version}' omnitopo) -> $(command -v omnitopo)"
(cd "$work" && omnitopo explore --world tunnel --max-sim-time 60 --out "$work/tunnel")
consumer /usr "$work/consumer-usr"
if [[ "${KEEP_PACKAGE:-0}" != 1 ]]; then dpkg -r omnitopo >/dev/null; fi
echo "package: ok"
