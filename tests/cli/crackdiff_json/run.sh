# crackdiff on crackkit JSON: exit 0 same (silent), 1 different with a summary
# naming counts, the first differing crack by id + JSON path and the largest
# numeric difference; --tol, --quiet, --ignore; exit 2 for unreadable files,
# invalid JSON, non-crackkit JSON and two different formats.
cat > a.json <<'J'
{"format": "crackkit.grow", "version": 1, "generator": "crackgrow 0.1.0", "grid": [16, 16],
 "cracks": [{"id": 0, "kind": "root", "path": [[1, 1], [2, 2]], "force": 1.5},
            {"id": 7, "kind": "branch", "path": [[2, 2], [3, 2]], "force": 0.25}]}
J
# Same content, other generator, a difference of 1e-9: the same.
sed -e 's/crackgrow 0.1.0/crackgrow 7.0.0/' -e 's/0.25}/0.250000001}/' a.json > same.json
# A moved node, a longer path and a force change.
sed -e 's/\[3, 2\]\]/[3, 3], [4, 3]]/' -e 's/1.5/1.625/' a.json > moved.json
echo "== same"; crackdiff a.json same.json; echo "exit $?"
echo "== same, verbose"; crackdiff -v a.json same.json; echo "exit $?"
echo "== tight tolerance"; crackdiff --tol 1e-12 a.json same.json; echo "exit $?"
echo "== different"; crackdiff a.json moved.json; echo "exit $?"
echo "== quiet"; crackdiff --quiet a.json moved.json; echo "exit $?"
echo "== ignore force, still a path difference"; crackdiff --ignore force a.json moved.json; echo "exit $?"
echo "== stdin"; crackdiff - a.json < same.json; echo "exit $?"
echo '{"format": "crackkit.cells", "version": 1, "generator": "crackvolumize 0.1.0", "cells": []}' > cells.json
echo '{"name": "left-pad", "version": "1.3.0"}' > package.json
printf '{"format": "crackkit.grow", "vers' > truncated.json
for b in missing.json cells.json package.json truncated.json; do
  echo "== $b"; crackdiff a.json $b 2>err; echo "exit $?"; head -n1 err
done
echo "== tol out of range"; crackdiff --tol -1 a.json a.json 2>err; echo "exit $?"; head -n1 err
echo "== one file"; crackdiff a.json 2>err; echo "exit $?"; head -n1 err
