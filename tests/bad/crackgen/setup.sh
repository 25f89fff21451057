# Bitmaps for crackgen's cutout mode (tests/cli/crackgen_modes/bitmaps.py):
# a good brick wall, and the bad ones (blank, all line, lines that enclose
# nothing, not an image, empty, truncated).
set -e
b="$SRC/tests/cli/crackgen_modes/bitmaps.py"
python3 "$b" bricks bricks.png 64 48
for k in blank black open_line dots; do python3 "$b" $k $k.png; done
head -c 40 bricks.png > truncated.png
printf 'not an image\n' > text.png
: > empty.png
