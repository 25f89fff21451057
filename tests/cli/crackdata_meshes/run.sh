# Regenerating the bundled meshes gives the committed bytes (OBJ and MTL),
# and leaves no temporary files behind.
crackdata meshes . || exit
ls -A | grep -vx -e .stdout -e .stderr
for f in "$DATA"/meshes/*; do
  cmp -s "$f" "$(basename "$f")" || echo "differs from data/meshes: $(basename "$f")"
done
