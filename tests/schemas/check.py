#!/usr/bin/env python3
"""Checks of the JSON Schemas themselves (tests/schemas/README.md):

    python3 tests/schemas/check.py negative SOURCE_DIR
        broken variants of committed, valid files (tests/golden/ref, data/) are
        refused by scripts/validate-json with exit 1 and the expected
        `FILE: /pointer: message` line; the valid files pass with exit 0.
    python3 tests/schemas/check.py coverage SOURCE_DIR
        every format the docs or the sources name has a schema; every schema's
        format is written by a tool (a "crackkit.<x>" literal in src/) or
        bundled (data/), is in docs/formats.md's table and links its schema;
        every schema is valid draft 2020-12 with an $id named after its file.

Prints one line per check; exit 0 when all pass.
"""
import copy
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

GROW = "tests/golden/ref/lib/plate_0.5_0.5.grow.json"
LAYERS = "tests/golden/ref/lib/plate_0.5_0.5.layers.json"
PSLG = "tests/golden/ref/lib/plate_0.5_0.5.pslg.json"
CELLS = "tests/golden/ref/lib/plate_0.5_0.5.cells.json"
PATTERN = "tests/golden/ref/lib/plate_0.5_0.5.pattern.json"
LIBRARY = "tests/golden/ref/lib/library.json"
PIECES = "tests/golden/ref/plate.pieces.json"
MATERIAL = "data/materials/glass.json"
PHYSICS = "data/materials/physics.json"


def setp(doc, path, value):
    d = doc
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value
    return doc


def delp(doc, path):
    d = doc
    for k in path[:-1]:
        d = d[k]
    del d[path[-1]]
    return doc


# (name, base file, edit, extra validate-json options, the start of a line expected after "FILE: ";
# a tuple: any of them, where jsonschema versions word a message differently)
NEGATIVE = [
    ("grow: missing field", GROW, lambda d: delp(d, ["cracks"]), [], "/: 'cracks' is a required property"),
    ("grow: wrong type", GROW, lambda d: setp(d, ["stats", "nodes"], "many"), [],
     "/stats/nodes: 'many' is not of type 'integer'"),
    ("grow: enum", GROW, lambda d: setp(d, ["cracks", 0, "end"], "stopped"), [],
     "/cracks/0/end: 'stopped' is not one of ['edge', 'collision', 'exhausted']"),
    ("grow: grid too small", GROW, lambda d: setp(d, ["grid"], [2, 33]), [], "/grid/0: 2 is less than the minimum of 3"),
    ("grow: a node of three numbers", GROW, lambda d: setp(d, ["cracks", 0, "start"], [1, 2, 3]), [],
     "/cracks/0/start: [1, 2, 3] is too long"),
    ("grow: unknown format", GROW, lambda d: setp(d, ["format"], "crackkit.gorw"), [],
     '/format: unknown format "crackkit.gorw" (known: '),
    ("grow: no format", GROW, lambda d: delp(d, ["format"]), [], "/format: missing: not a crackkit file"),
    ("grow: newer version", GROW, lambda d: setp(d, ["version"], 2), [], "/version: 1 was expected"),
    ("grow: other generator", GROW, lambda d: setp(d, ["generator"], "cracklayer 0.1.0"), [],
     "/generator: 'cracklayer 0.1.0' does not match '^crackgrow '"),
    ("grow: material out of range", GROW, lambda d: setp(d, ["material", "branch_depth"], 17), [],
     "/material/branch_depth: 17 is greater than the maximum of 16"),
    ("grow: unknown material field", GROW, lambda d: setp(d, ["material", "toughness"], 3), [],
     "/material: Additional properties are not allowed ('toughness' was unexpected)"),
    ("grow: absolute path", GROW, lambda d: setp(d, ["texture", "path"], "/home/me/plate.png"), [],
     "/texture/path: "),
    ("grow: branch with a null parent", GROW,
     lambda d: setp(d, ["cracks", 0], dict(d["cracks"][0], kind="branch")), [],
     "/cracks/0/parent: None is not of type 'integer'"),
    ("layers checked as grow (wrong format const)", LAYERS, lambda d: d, ["--schema", "grow"],
     "/format: 'crackkit.grow' was expected"),
    ("layers: link kind", LAYERS, lambda d: setp(d, ["links", 0, "kind"], "bend"), [],
     "/links/0/kind: 'bend' is not one of ['impact', 'start', 'branch', 'junction', 'edge', 'tip']"),
    ("pslg: an edge of four numbers", PSLG, lambda d: setp(d, ["layers", 0, "edges", 0], [0, 1, 2, 3]), [],
     "/layers/0/edges/0: [0, 1, 2, 3] should not be valid under"),
    ("pslg: no vertices", PSLG, lambda d: delp(d, ["layers", 0, "vertices"]), [],
     "/layers/0: 'vertices' is a required property"),
    ("cells: ring direction", CELLS, lambda d: setp(d, ["cells", 0, "outer", 0, 1], 0), [],
     "/cells/0/outer/0/1: 0 is not one of [1, -1]"),
    ("cells: an empty outer ring", CELLS, lambda d: setp(d, ["cells", 0, "outer"], []), [],
     ("/cells/0/outer: [] should be non-empty", "/cells/0/outer: [] is too short")),
    ("pattern: extra field", PATTERN, lambda d: setp(d, ["colour"], "red"), [],
     "/: Additional properties are not allowed ('colour' was unexpected)"),
    ("pattern: impact outside [0,1]^2", PATTERN, lambda d: setp(d, ["impact_uv"], [0.5, 1.5]), [],
     "/impact_uv/1: 1.5 is greater than the maximum of 1"),
    ("library: empty", LIBRARY, lambda d: setp(d, ["entries"], []), [],
     ("/entries: [] should be non-empty", "/entries: [] is too short")),  # jsonschema >= 4.21 / older
    ("library: sha256", LIBRARY, lambda d: setp(d, ["entries", 0, "pattern_sha256"], "0b7e"), [],
     "/entries/0/pattern_sha256: '0b7e' does not match '^[0-9a-f]{64}$'"),
    ("pieces: wrong type", PIECES, lambda d: setp(d, ["pieces", 0, "triangles"], "40"), [],
     "/pieces/0/triangles: '40' is not of type 'integer'"),
    ("pieces: repair kind", PIECES, lambda d: setp(d, ["target", "repairs"], [{"kind": "glue", "count": 1, "what": "x"}]),
     [], "/target/repairs/0/kind: 'glue' is not one of ["),
    ("material: missing field", MATERIAL, lambda d: delp(d, ["cost"]), [], "/: 'cost' is a required property"),
    ("material: unknown field", MATERIAL, lambda d: setp(d, ["toughness"], 3), [],
     "/: Additional properties are not allowed ('toughness' was unexpected)"),
    ("material: open bound", MATERIAL, lambda d: setp(d, ["branch_share"], 0), [],
     "/branch_share: 0 is less than or equal to the minimum of 0"),
    ("physics: no default", PHYSICS, lambda d: setp(d, ["materials"], d["materials"][1:]), [],
     "/materials: "),
]


def negative(src):
    tool = os.path.join(src, "scripts", "validate-json")
    fails = 0

    def run(args):  # one validate-json process for many files: {file: [what follows "FILE: "]}, exit code
        r = subprocess.run([sys.executable, tool, "-q"] + args, capture_output=True, text=True)
        out = {}
        for ln in r.stdout.splitlines():
            f, sep, rest = ln.partition(": ")
            out.setdefault(f if sep else "", []).append(rest if sep else ln)
        return out, r.returncode, r.stderr

    bases = sorted({c[1] for c in NEGATIVE})
    out, rc, err = run([os.path.join(src, b) for b in bases])
    if rc != 0 or out:
        fails += 1
        print(f"FAIL  the valid base files: exit {rc}, expected 0: {out} {err}")
    else:
        print(f"ok    the {len(bases)} base files are valid")
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}  # extra options -> [(case number, path)]
        for k, (name, base, edit, opts, want) in enumerate(NEGATIVE):
            with open(os.path.join(src, base), encoding="utf-8") as f:
                doc = edit(copy.deepcopy(json.load(f)))
            path = os.path.join(tmp, f"case{k}.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(doc, f, indent=2, sort_keys=True)
            runs.setdefault(tuple(opts), []).append((name, path, want))
        # Not JSON at all, a NaN, and a file that is not there.
        with open(os.path.join(src, GROW), encoding="utf-8") as f:
            text = f.read()
        broken = [("truncated JSON", text[: len(text) // 2], "not valid JSON: "),
                  ("NaN", text.replace('"rotation": ', '"rotation": NaN, "x": ', 1), "not valid JSON: NaN is not a JSON number"),
                  ("infinite", text.replace('"rotation": ', '"rotation": 1e999, "x": ', 1),
                   "the number 1e999 is out of the range of a double")]
        for k, (name, body, want) in enumerate(broken):
            path = os.path.join(tmp, f"broken{k}.json")
            with open(path, "w", encoding="utf-8") as f:
                f.write(body)
            runs[()].append((name, path, want))
        runs[()].append(("missing file", os.path.join(tmp, "nope.json"), "cannot read: "))
        total = 0
        for opts, cases in runs.items():
            out, rc, err = run(list(opts) + [c[1] for c in cases])
            if rc != 1:
                fails += 1
                print(f"FAIL  validate-json {' '.join(opts)}: exit {rc}, expected 1 ({err.strip()[:300]})")
            if "" in out:
                fails += 1
                print(f"FAIL  lines that do not start with 'FILE: ': {out[''][:3]}")
            for name, path, want in cases:
                total += 1
                got = out.get(path, [])
                wants = want if isinstance(want, tuple) else (want,)
                if any(g.startswith(w) for g in got for w in wants):
                    more = f" (and {len(got) - 1} more)" if len(got) > 1 else ""
                    print(f"ok    {name}: {[g for g in got if g.startswith(wants)][0]}{more}")
                else:
                    fails += 1
                    print(f"FAIL  {name}: no line starting '{wants[0]}'; got:")
                    for g in got[:8]:
                        print(f"        {g}")
    # validate-json's speed-ups (references inlined, a quick test of simple array
    # items) must change nothing: the same errors as the schemas as written
    # give with jsonschema's own keywords, on every broken and every base file.
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader("validate_json", tool)
    vj = importlib.util.module_from_spec(importlib.util.spec_from_loader("validate_json", loader))
    loader.exec_module(vj)
    fast, plain = vj.Schemas(vj.SCHEMA_DIR), vj.Schemas(vj.SCHEMA_DIR, fast=False)
    same = 0
    docs = []
    for b in bases:
        with open(os.path.join(src, b), encoding="utf-8") as f:
            docs.append((b, json.load(f)))
    for name, base, edit, opts, want in NEGATIVE:
        with open(os.path.join(src, base), encoding="utf-8") as f:
            docs.append((name, edit(copy.deepcopy(json.load(f)))))
    for name, doc in docs:
        fmt = doc.get("format")
        if fmt not in fast.by_format:
            continue
        a, b = vj.errors_of(fast.validator(fmt), doc), vj.errors_of(plain.validator(fmt), doc)
        if a == b:
            same += 1
        else:
            fails += 1
            print(f"FAIL  {name}: validate-json's errors differ from the plain validator's: {a} vs {b}")
    print(f"ok    validate-json gives the plain validator's errors on {same} files")
    print(f"negative: {'ok' if not fails else str(fails) + ' problem(s)'} ({total} broken files)")
    return 1 if fails else 0


def coverage(src):
    fails = []
    ok = []
    schema_dir = os.path.join(src, "docs", "schemas")
    schemas = {}  # format -> schema file name
    try:
        import jsonschema
    except ImportError:
        print("FAIL: the Python package jsonschema is missing (Debian: python3-jsonschema)")
        return 1
    for path in sorted(glob.glob(os.path.join(schema_dir, "*.schema.json"))):
        name = os.path.basename(path)
        with open(path, encoding="utf-8") as f:
            s = json.load(f)
        try:
            jsonschema.Draft202012Validator.check_schema(s)
        except jsonschema.SchemaError as e:
            fails.append(f"{name}: not a valid draft 2020-12 schema: {e.message}")
        if s.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
            fails.append(f"{name}: $schema is not draft 2020-12")
        if not str(s.get("$id", "")).endswith("/" + name):
            fails.append(f"{name}: $id {s.get('$id')!r} does not end in /{name}")
        if not s.get("title") or not s.get("description"):
            fails.append(f"{name}: no title or description")
        fmt = s.get("properties", {}).get("format", {}).get("const")
        if fmt:
            if name != fmt[len("crackkit."):] + ".schema.json":
                fails.append(f"{name}: covers {fmt}, so it should be named {fmt[len('crackkit.'):]}.schema.json")
            schemas[fmt] = name
            if s.get("properties", {}).get("version", {}) == {} or "format" not in s.get("required", []):
                fails.append(f"{name}: format and version must be described and format required")
    ok.append(f"{len(schemas)} format schemas: {', '.join(sorted(schemas))}")

    def read(p):
        with open(p, encoding="utf-8", errors="replace") as f:
            return f.read()

    docs = sorted(glob.glob(os.path.join(src, "docs", "*.md"))) + [os.path.join(src, "README.md")]
    in_docs = {}
    for p in docs:
        for m in re.finditer(r'[`"](crackkit\.[a-z]+)[`"]', read(p)):
            in_docs.setdefault(m.group(1), os.path.relpath(p, src))
    code = sorted(glob.glob(os.path.join(src, "src", "**", "*.[ch]pp"), recursive=True) +
                  glob.glob(os.path.join(src, "tools", "**", "*.[ch]pp"), recursive=True))
    in_code = {}
    for p in code:
        for m in re.finditer(r'"(crackkit\.[a-z]+)"', read(p)):
            in_code.setdefault(m.group(1), os.path.relpath(p, src))
    in_data = {}
    for p in sorted(glob.glob(os.path.join(src, "data", "**", "*.json"), recursive=True)):
        try:
            f = json.loads(read(p)).get("format")
        except (ValueError, AttributeError):
            continue
        if isinstance(f, str):
            in_data.setdefault(f, os.path.relpath(p, src))
    for fmt, where in sorted(in_docs.items()):
        if fmt not in schemas:
            fails.append(f"{fmt} (named in {where}) has no schema in docs/schemas/")
    for fmt, where in sorted(in_code.items()):
        if fmt not in schemas:
            fails.append(f"{fmt} (in {where}) has no schema in docs/schemas/")
    for fmt, where in sorted(in_data.items()):
        if fmt not in schemas:
            fails.append(f"{fmt} (in {where}) has no schema in docs/schemas/")
    table = read(os.path.join(src, "docs", "formats.md"))
    for fmt, name in sorted(schemas.items()):
        if fmt not in in_code and fmt not in in_data:
            fails.append(f"{name}: {fmt} is neither written by a tool (no \"{fmt}\" in src/ or tools/) nor bundled in data/")
        if fmt not in in_docs:
            fails.append(f"{name}: {fmt} is named in no doc")
        rows = [ln for ln in table.splitlines() if ln.startswith("| `" + fmt + "`")]
        if not rows:
            fails.append(f"{name}: {fmt} has no row in docs/formats.md's table")
        elif not any("schemas/" + name in r for r in rows):
            fails.append(f"{name}: docs/formats.md's row of {fmt} does not link schemas/{name}")
    ok.append(f"formats named in the docs: {len(in_docs)}, in the sources: {len(in_code)}, in data/: {len(in_data)}")
    for line in ok:
        print("ok    " + line)
    for line in fails:
        print("FAIL  " + line)
    print(f"coverage: {'ok' if not fails else str(len(fails)) + ' problem(s)'}")
    return 1 if fails else 0


def main(argv):
    if len(argv) != 2 or argv[0] not in ("negative", "coverage"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    return negative(argv[1]) if argv[0] == "negative" else coverage(argv[1])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
