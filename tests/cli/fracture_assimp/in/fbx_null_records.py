#!/usr/bin/env python3
"""Give a binary FBX the null records its nested node lists must end with:

  fbx_null_records.py IN.fbx OUT.fbx

Assimp 5.2.5's binary FBX exporter leaves them out (it passes the 25-byte
NULL_RECORD char array to a std::string parameter, which makes it an empty
string: assimp/assimp issue #4686, fixed by commit 2d372b302 after 5.2.5), so
its own reader refuses its output ("FBX-Tokenize ... block offset is out of
range"). This rewrites the node tree, every node as it was, with a
25-byte (13-byte before version 7500) null record after the children of each
node that has children, and every end offset recomputed; the top level's own
null record and the footer after it are kept, the footer's zero padding to a
multiple of 16 bytes redone for the new length. A file that already has its
null records comes out the same. Standard library only."""
import struct
import sys

MAGIC = b"Kaydara FBX Binary  \x00\x1a\x00"


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    data = open(sys.argv[1], "rb").read()
    if not data.startswith(MAGIC):
        print("%s: not a binary FBX" % sys.argv[1], file=sys.stderr)
        return 1
    version = struct.unpack_from("<I", data, len(MAGIC))[0]
    wide = version >= 7500
    head = "<QQQB" if wide else "<IIIB"
    head_len = struct.calcsize(head)
    null = b"\x00" * (25 if wide else 13)

    def read(at, end):
        """The node at `at` (ending no later than `end`): (its name and
        properties as bytes, its children, where it ends)."""
        stop, count, length, name_len = struct.unpack_from(head, data, at)
        if stop > end or stop <= at:
            raise ValueError("node at %d: end offset %d out of range" % (at, stop))
        props_at = at + head_len + name_len
        name = data[at + head_len:props_at]
        props = data[props_at:props_at + length]
        at = props_at + length
        children = []
        while at < stop:
            if stop - at == len(null) and data[at:stop] == null:
                break  # the null record that ends the children
            child, at = read(at, stop)
            children.append(child)
        return (name, count, props, children), stop

    def write(node, at):
        name, count, props, children = node
        body = bytearray(name + props)
        for child in children:
            body.extend(write(child, at + head_len + len(body)))
        if children:
            body.extend(null)
        stop = at + head_len + len(body)
        return struct.pack(head, stop, count, len(props), len(name)) + bytes(body)

    at, nodes = len(MAGIC) + 4, []
    while True:
        if data[at:at + len(null)] == null:
            break  # the top level's null record, then the footer
        node, at = read(at, len(data))
        nodes.append(node)
    out = bytearray(data[:len(MAGIC) + 4])
    for node in nodes:
        out.extend(write(node, len(out)))
    # the footer: the null record, a 16-byte id, zeros up to a multiple of
    # 16 (1 to 16 of them), then the rest; the padding follows the new length
    old = at + len(null) + 16
    old += 16 - old % 16
    out.extend(data[at:at + len(null) + 16])
    out.extend(b"\x00" * (16 - len(out) % 16))
    out.extend(data[old:])
    with open(sys.argv[2], "wb") as f:
        f.write(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
