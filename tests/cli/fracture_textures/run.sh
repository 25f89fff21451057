# Textured targets keep their textures in every output (docs/formats.md,
# "Textures in mesh outputs"): an OBJ+MTL with map_Kd, a GLB with an embedded
# image and a clamp/mirrored sampler, a .gltf with a data: URI, all made here
# (make_inputs.py), and an FBX that embeds the image, fractured to .glb,
# .gltf and .obj in another folder. The
# Khronos validator reports 0 errors on every glTF output; the GLB embeds the
# image (bufferView, no URI) and stays valid once moved; the .gltf's and
# .mtl's references resolve from the output's folder to the same bytes; the
# pieces' materials use the texture; the bytes repeat; a missing texture is a
# warning and the output is written without it; an existing other file of the
# same name is not overwritten; a later output that fails takes the pieces
# and their copied textures with it.
C=$SRC/tests/cli/fracture_textures
P=$SRC/tests/cli/fracture_data/grid3.json
python3 "$C/make_inputs.py" "$DATA/meshes/box.obj" || echo "make_inputs failed"
# (not -q: the warnings are part of what is checked)
frac() { fracture "$1" --pattern "$P" --impact 0.1,0.4,0.05 -o "$2" 2>>warnings.txt || echo "fracture $1 -> $2 failed"; }
mkdir out emb_out moved again
for f in glb gltf obj; do
  frac in/box.obj out/p.$f
  frac emb/box.glb emb_out/g.$f
done
frac emb/box.gltf emb_out/d.glb
frac emb/box.gltf emb_out/d.gltf
(cd again && cp -r ../in . && mkdir out && frac in/box.obj out/p.glb && frac in/box.obj out/p.gltf)
cmp -s out/p.glb again/out/p.glb && echo "GLB bytes repeat"
cmp -s out/p.gltf again/out/p.gltf && cmp -s out/checker.png again/out/checker.png && echo ".gltf bytes repeat"
cp out/p.glb moved/ && cp emb_out/g.glb moved/ && rm out/p.glb emb_out/g.glb
# The .gltf written beside its input references the texture where it is (no copy).
frac in/box.obj in/beside.gltf
# A different checker.png already in the output folder: kept, the copy is checker-2.png.
mkdir clash && printf 'not the texture' >clash/checker.png
frac in/box.obj clash/p.gltf
cat clash/checker.png; echo
# A JPEG (crackkit's own image writer) is embedded as image/jpeg; a BMP or a
# TGA, which glTF cannot hold, is written as a PNG of the same pixels into a
# GLB and beside a .gltf (with a warning), and kept as it is by an OBJ.
for t in jpg bmp tga; do
  crackgrow in/tex/checker.png --grid 9x9 -o grow.json --debug-png in/tex/photo.$t -q || echo "crackgrow $t failed"
  sed "s|tex/checker.png|tex/photo.$t|" in/box.mtl >in/$t.mtl && sed "s|mtllib box.mtl|mtllib $t.mtl|" in/box.obj >in/$t.obj
done
frac in/jpg.obj out/j.glb
frac in/bmp.obj out/b.glb
frac in/bmp.obj out/b.gltf
frac in/bmp.obj out/b.obj
frac in/tga.obj out/t.glb
# A texture that cannot be found: a warning naming it, the output without an image.
frac in/missing.obj out/m.glb
frac in/missing.obj out/m.obj
# An FBX that embeds its texture (Assimp's own binary export of the GLB, its
# null records put back: see fracture_assimp): the image travels on.
mkdir fbx_out
assimp export emb/box.glb emb/exported.fbx -ffbx >/dev/null 2>&1 || echo "assimp export -ffbx failed"
python3 "$SRC/tests/cli/fracture_assimp/in/fbx_null_records.py" emb/exported.fbx emb/box.fbx || echo "fbx_null_records failed"
frac emb/box.fbx fbx_out/f.glb
frac emb/box.fbx fbx_out/f.gltf
sed "s|$PWD/||" warnings.txt
node "$SRC/tests/gltf/validate.js" moved/p.glb out/p.gltf moved/g.glb emb_out/g.gltf emb_out/d.glb emb_out/d.gltf \
  in/beside.gltf clash/p.gltf out/m.glb out/j.glb out/b.glb out/b.gltf out/t.glb fbx_out/f.glb fbx_out/f.gltf
python3 - <<'PY'
import json, os, struct
def load(path):
    b = open(path, "rb").read()
    if path.endswith(".glb"):
        n = struct.unpack("<I", b[12:16])[0]
        j = json.loads(b[20:20 + n])
        return j, b[20 + n + 8:]
    return json.loads(b), None
def check(path, name, tex=open("in/tex/checker.png", "rb").read()):
    j, binchunk = load(path)
    imgs = j.get("images", [])
    used = sum(1 for m in j["meshes"] for p in m["primitives"]
               if "baseColorTexture" in j["materials"][p["material"]]["pbrMetallicRoughness"])
    pieces = len(j["nodes"])
    line = "%s: %d pieces, %d images, %d primitives textured" % (name, pieces, len(imgs), used)
    for im in imgs:
        if binchunk is not None:
            v = j["bufferViews"][im["bufferView"]]
            data = binchunk[v["byteOffset"]:v["byteOffset"] + v["byteLength"]]
            line += ", embedded %s (no uri: %s, same bytes: %s)" % (im["mimeType"], "uri" not in im, data == tex)
        else:
            f = os.path.join(os.path.dirname(path), im["uri"])
            line += ", uri %s (resolves: %s, same bytes: %s)" % (im["uri"], os.path.isfile(f),
                                                                 os.path.isfile(f) and open(f, "rb").read() == tex)
    if j.get("samplers"):
        line += ", samplers %s" % j["samplers"]
    print(line)
check("moved/p.glb", "obj+mtl -> glb (moved)")
check("out/p.gltf", "obj+mtl -> gltf")
check("moved/g.glb", "glb -> glb (moved)")
check("emb_out/g.gltf", "glb -> gltf")
check("emb_out/d.glb", "data: uri -> glb")
check("emb_out/d.gltf", "data: uri -> gltf")
check("in/beside.gltf", "gltf beside its input")
check("clash/p.gltf", "gltf where checker.png is another file")
check("out/m.glb", "missing texture -> glb")
check("out/j.glb", "jpeg -> glb", open("in/tex/photo.jpg", "rb").read())
check("out/b.glb", "bmp -> glb (as PNG)")
import zlib
def png_pixels(b):  # 8-bit, non-interlaced RGB/RGBA, as rows of bytes
    at, idat, w = 8, b"", 0
    while at < len(b):
        n, kind = struct.unpack(">I4s", b[at:at + 8])
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", b[at + 8:at + 18])
        if kind == b"IDAT":
            idat += b[at + 8:at + 8 + n]
        at += 12 + n
    bpp = {2: 3, 6: 4}[colour]
    raw, rows, prev = zlib.decompress(idat), [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (w * bpp + 1)], bytearray(raw[y * (w * bpp + 1) + 1:(y + 1) * (w * bpp + 1)])
        for i in range(len(line)):
            a = line[i - bpp] if i >= bpp else 0
            c = prev[i - bpp] if i >= bpp else 0
            p = a + prev[i] - c
            pred = [0, a, prev[i], (a + prev[i]) // 2,
                    a if abs(p - a) <= abs(p - prev[i]) and abs(p - a) <= abs(p - c) else prev[i] if abs(p - prev[i]) <= abs(p - c) else c][f]
            line[i] = (line[i] + pred) & 255
        rows.append(bytes(line)); prev = line
    return w, h, rows
def bmp_pixels(b):  # 24-bit, bottom-up, BGR rows padded to 4 bytes
    off, w, h = struct.unpack("<I", b[10:14])[0], *struct.unpack("<ii", b[18:26])
    stride = (w * 3 + 3) & ~3
    rows = [bytes(x for px in range(w) for x in b[off + y * stride + 3 * px:off + y * stride + 3 * px + 3][::-1])
            for y in range(h)]
    return w, h, rows[::-1]
bmp = bmp_pixels(open("in/tex/photo.bmp", "rb").read())
j, binchunk = load("out/b.glb")
v = j["bufferViews"][j["images"][0]["bufferView"]]
print("bmp -> glb: the PNG has the BMP's pixels:",
      png_pixels(binchunk[v["byteOffset"]:v["byteOffset"] + v["byteLength"]]) == bmp)
jg, _ = load("out/b.gltf")
print("bmp -> gltf:", jg["images"][0]["uri"], "has the BMP's pixels:",
      png_pixels(open("out/" + jg["images"][0]["uri"], "rb").read()) == bmp)
jt, bt = load("out/t.glb")
v = jt["bufferViews"][jt["images"][0]["bufferView"]]
print("tga -> glb:", jt["images"][0]["mimeType"], "the same picture's pixels:",
      png_pixels(bt[v["byteOffset"]:v["byteOffset"] + v["byteLength"]]) == bmp)
check("fbx_out/f.glb", "fbx, embedded -> glb")
check("fbx_out/f.gltf", "fbx, embedded -> gltf")
for mtl, t in (("out/p.mtl", "checker.png"), ("emb_out/g.mtl", "checker.png"), ("out/m.mtl", ""), ("out/b.mtl", "photo.bmp")):
    tex = t and open("in/tex/" + t, "rb").read()
    maps = [l.split()[1] for l in open(mtl) if l.startswith("map_Kd")]
    ok = [os.path.isfile(os.path.join(os.path.dirname(mtl), m)) and
          open(os.path.join(os.path.dirname(mtl), m), "rb").read() == tex for m in maps]
    print(mtl, "map_Kd", maps, "resolve to the texture:", ok)
j, _ = load("out/m.glb")
print("missing texture keeps the colour:", [m["pbrMetallicRoughness"]["baseColorFactor"] for m in j["materials"]][0])
print("files in out/:", sorted(os.listdir("out")))
print("files in emb_out/:", sorted(os.listdir("emb_out")))
print("files in fbx_out/:", sorted(os.listdir("fbx_out")))
PY
# A later output that fails (the manifest's name is a folder): exit 4, one
# error line, and nothing of the run is left, neither the pieces nor the
# texture copied beside them (.gltf: checker.png; .obj: its .mtl and
# photo.bmp); the folder that was in the way stays.
for f in p.gltf:box b.obj:bmp; do
  out=${f%%:*} in=${f##*:}
  rm -rf fail && mkdir -p fail/m.json
  fracture in/$in.obj --pattern "$P" --impact 0.1,0.4,0.05 -o fail/$out --manifest fail/m.json -q 2>fail.txt
  echo "$out, the manifest fails: exit $?, error lines $(grep -c 'error:' fail.txt), left in fail/: $(ls fail | tr '\n' ' ')"
done
