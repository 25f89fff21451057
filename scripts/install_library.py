#!/usr/bin/env python3
"""Installs a pattern library: library.json and, for each entry, its
PATTERN.json and the OBJ that names, at the same relative paths (the
stages' other files, GROW.json to CELLS.json and the debug pictures, stay
behind). Usage: install_library.py LIBRARY.json DEST_DIR

Exit 1, with one line naming the file, when library.json or a file it
names is missing or not what it should be; nothing is half-installed: the
files go to a temporary folder beside DEST_DIR, which then replaces it."""
import json
import os
import shutil
import sys
import tempfile


def fail(path, what):
    sys.exit("install_library: %s: %s" % (path, what))


def load(path, fmt):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail(path, "cannot read it as JSON (%s)" % e)
    if j.get("format") != fmt:
        fail(path, 'not a %s file (its "format" is %r)' % (fmt, j.get("format")))
    return j


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: install_library.py LIBRARY.json DEST_DIR")
    library, dest = sys.argv[1], os.path.abspath(sys.argv[2])
    root = os.path.dirname(os.path.abspath(library))
    files = {"library.json": os.path.abspath(library)}
    for entry in load(library, "crackkit.library").get("entries", []):
        rel = entry.get("pattern", "")
        if not rel or os.path.isabs(rel) or ".." in rel.split("/"):
            fail(library, "an entry's pattern %r is not a path inside the library's folder" % rel)
        pattern = os.path.join(root, rel)
        files[rel] = pattern
        obj = load(pattern, "crackkit.pattern").get("obj", "")
        obj_rel = os.path.normpath(os.path.join(os.path.dirname(rel), obj))
        if not obj or obj_rel.startswith(".."):
            fail(pattern, "its obj %r is not beside it" % obj)
        if not os.path.isfile(os.path.join(root, obj_rel)):
            fail(os.path.join(root, obj_rel), "missing")
        files[obj_rel] = os.path.join(root, obj_rel)
    os.makedirs(os.path.dirname(dest), exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=".library-", dir=os.path.dirname(dest))
    try:
        for rel, src in sorted(files.items()):
            os.makedirs(os.path.join(tmp, os.path.dirname(rel)), exist_ok=True)
            shutil.copyfile(src, os.path.join(tmp, rel))
        if os.path.isdir(dest):
            shutil.rmtree(dest)
        os.replace(tmp, dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print("installed %d patterns in %s" % ((len(files) - 1) // 2, dest))


if __name__ == "__main__":
    main()
