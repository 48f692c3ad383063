#!/usr/bin/env bash
# Configures and builds faultbench in build/ (Release, warnings as errors), then installs it
# (cmake --install) so that `faultbench` is on the PATH with its data: into /usr/local
# (PREFIX/bin/faultbench, PREFIX/share/faultbench), or FAULTBENCH_PREFIX; through sudo when the
# prefix is not writable. FAULTBENCH_PREFIX= (empty) builds without installing.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFAULTBENCH_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
prefix=${FAULTBENCH_PREFIX-/usr/local}
[ -n "$prefix" ] || exit 0
if [ "$(id -u)" = 0 ] || { mkdir -p "$prefix" 2>/dev/null && [ -w "$prefix" ]; }; then
  cmake --install build --prefix "$prefix" >/dev/null
else
  sudo cmake --install build --prefix "$prefix" >/dev/null
fi
echo "installed $prefix/bin/faultbench and its data in $prefix/share/faultbench"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "note: $prefix/bin is not on your PATH; add it, or run $prefix/bin/faultbench" ;;
esac
