# Both image readers give byte-identical GROW.json and LAYERS.json: the
# built-in one (stb_image, libjpeg: default for PNG/JPEG/BMP/TGA/HDR) and the OpenImageIO
# module (CRACKKIT_IMAGE_READER=oiio), on every bundled texture and on 16-bit,
# odd-sized and float files written by oiiotool. Then: without the module a
# PNG still works, and a TIFF is one clear error.
set -u
oiiotool "$DATA/textures/fig35.png" "$DATA/textures/fbm.png" --chappend "$DATA/textures/wood.png" --chappend \
  -d uint16 -o rgb16.png
oiiotool --pattern noise:type=uniform:min=0:max=1 67x45 1 -d uint16 -o odd16.png
oiiotool "$DATA/textures/wood.png" "$DATA/textures/fbm.png" --chappend "$DATA/textures/fig35.png" --chappend -o rgb.jpg
oiiotool "$DATA/textures/fbm16.png" -d uint16 -o rgb.bmp  # (grey in BMP: 24-bit RGB)
oiiotool "$DATA/textures/radial.png" "$DATA/textures/plate.png" --chappend "$DATA/textures/bowl.png" --chappend -o rgb.tga
oiiotool "$DATA/textures/fbm.png" "$DATA/textures/glassy.png" --chappend "$DATA/textures/fig35.png" --chappend -d float -o rgb.hdr
oiiotool "$DATA/textures/fbm16.png" -d float -o f.tif
mkdir -p light oiio
for t in "$DATA"/textures/*.png; do cp "$t" .; done
for n in *.png rgb.jpg rgb.bmp rgb.tga rgb.hdr f.tif; do
  # each reader in its own folder, with the same names, so the files' own
  # references (texture, grow.json) are the same
  for r in light oiio; do
    rd=$r; [ "$r" = light ] && rd=
    (cd $r && CRACKKIT_IMAGE_READER=$rd crackgrow -q "../$n" -o "$n.grow.json" --grid 129x129 --impact 0.4,0.6 --seed 2 &&
      CRACKKIT_IMAGE_READER=$rd cracklayer -q "$n.grow.json" -o "$n.layers.json" --layers 4) || echo "$n: failed ($r)"
  done
  cmp -s "light/$n.grow.json" "oiio/$n.grow.json" || echo "$n: GROW.json differs"
  cmp -s "light/$n.layers.json" "oiio/$n.layers.json" || echo "$n: LAYERS.json differs"
done
echo "compared $(ls light/*.layers.json | wc -l) textures"
# Without the module: PNG fine, TIFF one line.
export CRACKKIT_OIIO_MODULE=/nonexistent/libcrackkit_oiio.so
crackgrow -q fig35.png -o nomod.json --grid 65x65 && echo "png without the module: ok"
crackgrow -q f.tif -o nomod.json --grid 65x65 2>err.txt; echo "tif without the module: exit $?"
sed "s|$PWD/||" err.txt
