# Another seed grows other paths; the same seed the same bytes.
cp "$DATA/textures/radial.png" .
crackgrow radial.png -o s1.json --seed 1
crackgrow radial.png -o s2.json --seed 2
crackgrow radial.png -o s1b.json --seed 1
cmp -s s1.json s1b.json && echo "seed 1 twice: same bytes"
cmp -s s1.json s2.json || echo "seed 1 and seed 2 differ"
