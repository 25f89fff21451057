# The example regression script of docs/crackdiff.md, taken from the page
# itself, run on a small ref/ + out/ tree: same files pass, a changed file,
# a broken file and a missing file are each listed, and the exit is 1.
awk '/^## A regression script/{s=1} s && /^```bash$/{p=1; next} p && /^```$/{exit} p' "$SRC/docs/crackdiff.md" > regress.sh
mkdir -p ref/lib out/lib
g='{"format": "crackkit.grow", "version": 1, "generator": "crackgrow 0.1.0", "cracks": [{"id": 0, "force": 1.5}]}'
echo "$g" > ref/grow.json; echo "$g" | sed 's/0.1.0/0.2.0/' > out/grow.json
echo "$g" > ref/lib/a.json; echo "$g" | sed 's/1.5/1.75/' > out/lib/a.json
echo "$g" > ref/lib/b.json; echo '{"format": "crackkit.grow", ' > out/lib/b.json
echo "$g" > ref/lib/c.json
echo "notes" > ref/README.txt
echo "== all same but one changed, one broken, one missing"
bash regress.sh; echo "exit $?"
echo "== fixed"
cp ref/lib/*.json out/lib/
bash regress.sh; echo "exit $?"
