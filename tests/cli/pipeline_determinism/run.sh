# The whole pipeline (make lib demo's rules) three times, twice and once with
# make -j4: every output byte-identical; touching one texture rebuilds exactly
# what depends on it (tests/determinism/run.sh, docs/testing.md). Small
# settings so it stays a few minutes on 2 cores: three textures (the demo's
# fracture picks plate and bowl entries), two impacts, a 33x33 grid, 2 layers.
export LIB_TEXTURES="bowl fig35 plate" LIB_MORE_TEXTURES= LIB_IMPACTS="c q1"
export LIB_GROW_OPTS="--grid 33x33" LIB_LAYER_OPTS="--layers 2 --depth 0.1"
bash "$SRC/tests/determinism/run.sh" "$(dirname "$(command -v crackgrow)")" "$SRC" >log.txt 2>err.txt
rc=$?
if [ $rc -eq 0 ]; then echo "determinism: ok"; else cat log.txt; tail -n 20 err.txt; fi
