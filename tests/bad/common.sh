# Shared by tests/bad/*/setup.sh (sourced), which run in the prepared folder
# with $DATA, $SRC and the built tools on PATH (tests/bad/run_bad.sh).

# good_inputs STAGE: real stage outputs on a bundled texture (fig 3.5's, 33x33
# grid, 2 layers), made by the tools themselves so the corpus follows format
# changes, up to STAGE: grow, layers, pslg, cells or pattern.
good_inputs() {
  local s
  cp "$DATA/textures/fig35.png" fig35.png
  for s in grow layers pslg cells pattern; do
    case $s in
      grow) crackgrow fig35.png --grid 33x33 -o grow.json -q ;;
      layers) cracklayer grow.json --layers 2 -o layers.json -q ;;
      pslg) crackenclose layers.json -o pslg.json -q ;;
      cells) crackvolumize pslg.json -o cells.json -q ;;
      pattern) crackmesh cells.json -o pattern.obj --json pattern.json -q ;;
    esac
    if [ "$s" = "$1" ]; then return 0; fi
  done
}

# foreign_files SCENE: valid files of other tools that are not crackkit's:
# package.json (npm), roads.json (GeoJSON), SCENE (a glTF document with no
# meshes), and an empty empty.json.
foreign_files() {
  : > empty.json
  printf '{"name": "left-pad", "version": "1.3.0", "main": "index.js"}\n' > package.json
  printf '{"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[1, 2], [3, 4]]}, "properties": {}}]}\n' > roads.json
  printf '{"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0}\n' > "$1"
}
