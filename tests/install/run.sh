#!/usr/bin/env bash
# The installed package, as a game's build uses it: `cmake --install` into a
# fresh prefix, then a program outside the tree (consumer/) built against it
# twice, by find_package(crackkit) and by pkg-config, and run: it breaks the
# bundled box with a pattern the installed crackgen makes, into closed pieces
# of the box's volume. Also checks the installed tree: tools, man pages, the
# pattern library's install (scripts/install_library.py, as `make install`).
# Usage: run.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
for t in crackgrow cracklayer crackenclose crackvolumize crackmesh crackgen fracture crackdiff crackdata crackview; do
  [ -x "$prefix/bin/$t" ] || { echo "not installed: bin/$t"; exit 1; }
  [ -s "$prefix/share/man/man1/$t.1" ] || { echo "no man page: share/man/man1/$t.1"; exit 1; }
  grep -q '^\.SH OPTIONS' "$prefix/share/man/man1/$t.1" || { echo "man page without options: $t.1"; exit 1; }
done
for f in include/crackkit/crackkit.hpp include/crackkit/version.hpp lib/cmake/crackkit/crackkitConfig.cmake \
         lib/pkgconfig/crackkit.pc lib/crackkit/crackkit-assimp-import; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
ls "$prefix"/lib/libcrackkit.so* >/dev/null

# A pattern by the installed crackgen, in a library of its own.
mkdir -p "$work/lib"
"$prefix/bin/crackgen" voronoi -q --cells 10 -o "$work/lib/pattern.obj"
printf '{"format": "crackkit.library", "version": 1, "generator": "install test", "entries": [{"texture": "voronoi", "material": "generated", "impact": [0.5, 0.5], "pattern": "pattern.json"}]}\n' \
  >"$work/lib/library.json"

# Installed as `make install` installs the bundled library (the patterns and
# their OBJs, nothing else): the programs below read it there.
python3 "$src/scripts/install_library.py" "$work/lib/library.json" "$prefix/share/crackkit/library" >/dev/null
[ "$(cd "$prefix/share/crackkit/library" && find . -type f | sort | tr '\n' ' ')" = "./library.json ./pattern.json ./pattern.obj " ] ||
  { echo "install_library.py installed: $(find "$prefix/share/crackkit/library" -type f)"; exit 1; }
lib=$prefix/share/crackkit/library/library.json
grep -q 'share/crackkit/library/library.json' "$prefix/lib/cmake/crackkit/crackkitConfig.cmake" ||
  { echo "crackkitConfig.cmake does not give crackkit_LIBRARY_JSON"; exit 1; }

# 1. find_package(crackkit)
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/break_mesh" "$lib" "$src/data/meshes/box.obj" "$work/cmake.glb"
python3 "$src/tests/gltf/closed_by_position.py" "$work/cmake.glb" >/dev/null || { echo "cmake.glb: a piece is not closed by position"; exit 1; }

# 2. pkg-config
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs crackkit)
# shellcheck disable=SC2086
g++ -O1 "$src/tests/install/consumer/main.cpp" -o "$work/break_mesh_pc" $flags -Wl,-rpath,"$prefix/lib"
"$work/break_mesh_pc" "$lib" "$src/data/meshes/box.obj" "$work/pc.glb"
cmp "$work/cmake.glb" "$work/pc.glb" || { echo "the two builds broke the box differently"; exit 1; }
echo "install: ok"
