#!/usr/bin/env python3
"""Re-encode a text DirectX .x file ("xof 0303txt 0032", as Assimp's own
exporter writes it) in the two binary forms, token for token, so the
geometry is exactly the text file's:

  x_binary.py TEXT.x BINARY.x COMPRESSED.x [COMPRESSED_TEXT.x]

BINARY.x is "xof 0303bin 0032": after the 16-byte header, 2-byte
little-endian tokens. Templates keep their keywords, names, GUIDs and
integers ("[16]" -> TOKEN_INTEGER); data objects keep their names and braces,
a quoted string becomes TOKEN_STRING with its terminator token, and each run
of numbers of one kind becomes one TOKEN_INTEGER_LIST or TOKEN_FLOAT_LIST
(32-bit floats) with the ',' and ';' separators dropped, as the format has
them. Assimp's reader (XFileParser, 5.2) reads a Mesh's counts, vertices and
faces with ReadInt/ReadFloat, which take the next list token and then its
items one by one across calls, so a list may span several values.

COMPRESSED.x is "xof 0303bzip0032": the header, a DWORD with the size of the
uncompressed file (header included), then MSZIP blocks of at most 32768
uncompressed bytes, each a WORD with its uncompressed size, a WORD with its
compressed size counting the "CK" signature, "CK", and one raw deflate
stream that uses the previous block's bytes as its dictionary. Assimp 5.2
skips the DWORD and the first block's size WORD (6 bytes), then walks the
blocks by the compressed-size WORD, so that WORD must count the signature.
COMPRESSED_TEXT.x is "xof 0303tzip0032": the text file's body (after its
16-byte header) compressed the same way.
Standard library only."""
import re
import struct
import sys
import uuid
import zlib

TOKEN = {"name": 1, "string": 2, "integer": 3, "guid": 5, "int_list": 6, "float_list": 7,
         "{": 10, "}": 11, "(": 12, ")": 13, "[": 14, "]": 15, "<": 16, ">": 17, ".": 18,
         ",": 19, ";": 20, "template": 31}
KEYWORDS = {"WORD": 40, "DWORD": 41, "FLOAT": 42, "DOUBLE": 43, "CHAR": 44, "UCHAR": 45,
            "SWORD": 46, "SDWORD": 47, "void": 48, "string": 49, "unicode": 50, "cstring": 51,
            "array": 52}
LEXEME = re.compile(r'\s+|//[^\n]*|#[^\n]*|"(?P<str>[^"]*)"|<(?P<guid>[0-9A-Fa-f-]{36})>'
                    r'|(?P<num>-?\d+(?P<frac>\.\d*)?(?:[eE][-+]?\d+)?)'
                    r'|(?P<name>[A-Za-z_][A-Za-z0-9_-]*)|(?P<punct>\[\.\.\.\]|[{}\[\];,.()<>])')


def tokens(text):
    """The text file's tokens: (kind, value)."""
    at = 0
    while at < len(text):
        m = LEXEME.match(text, at)
        if not m:
            raise ValueError("cannot read the text .x at offset %d: %r" % (at, text[at:at + 20]))
        at = m.end()
        if m.group("str") is not None:
            yield "string", m.group("str")
        elif m.group("guid"):
            yield "guid", m.group("guid")
        elif m.group("num"):
            yield ("float" if m.group("frac") or "e" in m.group("num").lower() else "int"), m.group("num")
        elif m.group("name"):
            yield "name", m.group("name")
        elif m.group("punct") == "[...]":
            for p in "[...]":
                yield "punct", p
        elif m.group("punct"):
            yield "punct", m.group("punct")


def encode(text):
    out = bytearray(b"xof 0303bin 0032")
    word = lambda t: out.extend(struct.pack("<H", t))
    run_kind, run = None, []

    def flush_run():
        nonlocal run_kind, run
        if run:
            word(TOKEN["int_list" if run_kind == "int" else "float_list"])
            out.extend(struct.pack("<I", len(run)))
            out.extend(struct.pack("<%d%s" % (len(run), "I" if run_kind == "int" else "f"), *run))
        run_kind, run = None, []

    depth_in_template = 0
    toks = list(tokens(text[text.index("\n") + 1:]))  # after the "xof 0303txt 0032" line
    for i, (kind, value) in enumerate(toks):
        if depth_in_template:
            # template body: every token stays, numbers as single integers
            if kind == "name" and value in KEYWORDS:
                word(KEYWORDS[value])
            elif kind == "name":
                word(TOKEN["name"]); out.extend(struct.pack("<I", len(value))); out.extend(value.encode())
            elif kind == "guid":
                word(TOKEN["guid"]); out.extend(uuid.UUID(value).bytes_le)
            elif kind == "int":
                word(TOKEN["integer"]); out.extend(struct.pack("<I", int(value)))
            elif kind == "punct":
                word(TOKEN[value])
                depth_in_template += {"{": 1, "}": -1}.get(value, 0)
            else:
                raise ValueError("unexpected %s %r in a template" % (kind, value))
            continue
        if kind in ("int", "float"):
            if run_kind not in (None, kind):
                flush_run()
            run_kind = kind
            run.append(int(value) if kind == "int" else float(value))
            continue
        if kind == "punct" and value in ",;":
            continue  # separators: implied by the lists in the binary form
        flush_run()
        if kind == "name" and value == "template":
            word(TOKEN["template"])
            if toks[i + 2] != ("punct", "{"):
                raise ValueError("template without a brace")
        elif kind == "name":
            word(TOKEN["name"]); out.extend(struct.pack("<I", len(value))); out.extend(value.encode())
        elif kind == "string":
            # TOKEN_STRING, its length and chars, then its terminator token
            word(TOKEN["string"]); out.extend(struct.pack("<I", len(value))); out.extend(value.encode())
            word(TOKEN[";"])
        elif kind == "guid":
            word(TOKEN["guid"]); out.extend(uuid.UUID(value).bytes_le)
        elif kind == "punct":
            word(TOKEN[value])
            if value == "{" and i >= 2 and toks[i - 2] == ("name", "template"):
                depth_in_template = 1
        else:
            raise ValueError("unexpected %s %r" % (kind, value))
    flush_run()
    return bytes(out)


def compress(whole, header=b"xof 0303bzip0032"):
    body = whole[16:]
    out = bytearray(header)
    out.extend(struct.pack("<I", len(whole)))
    previous = b""
    for at in range(0, len(body), 32768):
        chunk = body[at:at + 32768]
        z = zlib.compressobj(9, zlib.DEFLATED, -15, zdict=previous) if previous else \
            zlib.compressobj(9, zlib.DEFLATED, -15)
        data = z.compress(chunk) + z.flush()
        out.extend(struct.pack("<HH", len(chunk), len(data) + 2))
        out.extend(b"CK")
        out.extend(data)
        previous = chunk
    return bytes(out)


def main():
    if len(sys.argv) not in (4, 5):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        text = f.read()
    if not text.startswith("xof 0303txt 0032"):
        print("%s: not a text .x file" % sys.argv[1], file=sys.stderr)
        return 1
    binary = encode(text)
    with open(sys.argv[2], "wb") as f:
        f.write(binary)
    with open(sys.argv[3], "wb") as f:
        f.write(compress(binary))
    if len(sys.argv) == 5:
        with open(sys.argv[4], "wb") as f:
            f.write(compress(text.encode(), b"xof 0303tzip0032"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
