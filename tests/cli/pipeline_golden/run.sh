# Golden regression: every stage on two bundled textures, two bundled meshes
# fractured with the library they make, compared with crackdiff against
# tests/golden/ref/ (tests/golden/run.sh; refresh: bash tests/golden/run.sh
# build/bin --refresh, then read git diff --stat tests/golden/ref).
bash "$SRC/tests/golden/run.sh" "$(dirname "$(command -v crackgrow)")" >log.txt 2>&1
rc=$?
if [ $rc -eq 0 ]; then echo "golden: ok"; else grep -v '^same ' log.txt; fi
