# crackview's inputs (headless --screenshot runs under xvfb-run): the fracture
# tests' slab and library, bundled plate, and broken or foreign files.
set -e
D="$SRC/tests/cli/fracture_data"
cp "$D/slab.obj" "$D/grid3.json" "$D/grid3.obj" "$D/library.json" .
: > empty.obj
: > empty.json
head -c 200 slab.obj > truncated.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > index.obj
printf '{"name": "left-pad", "version": "1.3.0", "main": "index.js"}\n' > package.json
printf '{"type": "FeatureCollection", "features": []}\n' > roads.json
printf '{"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0}\n' > scene.gltf
printf '{"format": "crackkit.pattern", "version": 7, "generator": "crackmesh 9.0.0"}\n' > newer.json
printf 'glTF\x02\x00\x00\x00\x00\x10\x00\x00' > truncated.glb
cp "$DATA/textures/fig35.png" fig35.png
