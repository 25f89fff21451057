# Generated strength textures for the chain sweep (tests/cli/chain_sweep):
# 8-bit grey TGA files (a format crackkit reads built in), 96x96, one per
# kind the issue names: noise, stripes, dots, flat, extreme contrast, plus
# all-black and all-white. Deterministic (its own LCG, no Python RNG).
import math, struct, sys

N = 96
def lcg(seed):
    s = seed & 0xFFFFFFFF
    while True:
        s = (1664525 * s + 1013904223) & 0xFFFFFFFF
        yield s / 4294967296.0

def value_noise(seed, cells):
    g = lcg(seed)
    lat = [[next(g) for _ in range(cells + 1)] for _ in range(cells + 1)]
    def f(x, y):
        fx, fy = x * cells, y * cells
        i, j = min(int(fx), cells - 1), min(int(fy), cells - 1)
        u, v = fx - i, fy - j
        u, v = u * u * (3 - 2 * u), v * v * (3 - 2 * v)
        a = lat[j][i] + (lat[j][i + 1] - lat[j][i]) * u
        b = lat[j + 1][i] + (lat[j + 1][i + 1] - lat[j + 1][i]) * u
        return a + (b - a) * v
    return f

n1, n2 = value_noise(7, 6), value_noise(11, 17)
def noise(x, y): return 0.65 * n1(x, y) + 0.35 * n2(x, y)
def stripes(x, y): return 0.5 + 0.5 * math.sin(2 * math.pi * 7 * (0.8 * x + 0.6 * y))
def dots(x, y):
    cx, cy = (x * 8) % 1 - 0.5, (y * 8) % 1 - 0.5
    return 1.0 if cx * cx + cy * cy < 0.09 else 0.15
def flat(x, y): return 0.5
def contrast(x, y):  # hard 0/1 blocks at random
    g = (int(x * 12) * 73856093 ^ int(y * 12) * 19349663) & 0xFFFF
    return 1.0 if g % 3 == 0 else 0.0
def black(x, y): return 0.0
def white(x, y): return 1.0

KINDS = dict(noise=noise, stripes=stripes, dots=dots, flat=flat, contrast=contrast, black=black, white=white)

def write_tga(path, f):
    # Type 3 (uncompressed grey), 8 bits, origin top-left (descriptor bit 5).
    head = struct.pack('<BBBHHBHHHHBB', 0, 0, 3, 0, 0, 0, 0, 0, N, N, 8, 0x20)
    px = bytes(max(0, min(255, int(round(255 * f(i / (N - 1), j / (N - 1)))))) for j in range(N) for i in range(N))
    with open(path, 'wb') as o:
        o.write(head + px)

for name, f in KINDS.items():
    write_tga(f"{sys.argv[1]}/{name}.tga", f)
