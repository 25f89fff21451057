# Regenerating the bundled textures gives the committed bytes, file by file,
# and leaves no temporary files behind.
crackdata textures . || exit
ls -A | grep -vx -e .stdout -e .stderr
for f in "$DATA"/textures/*.png; do
  cmp -s "$f" "$(basename "$f")" || echo "differs from data/textures: $(basename "$f")"
done
