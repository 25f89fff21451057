#!/usr/bin/env python3
"""A tool's man page (roff, section 1) from its own --help and --version, as
help2man does: the help text is the one source, so the page cannot drift
from the tool. Usage: manpage.py TOOL_BINARY OUT.1

The page: NAME (the tool and its one-line purpose), SYNOPSIS (the usage
line), DESCRIPTION (the help's lead text), ARGUMENTS and OPTIONS (one
tagged paragraph each, with CLI11's type and default), EXIT STATUS (the
help's "Exit codes"), SEE ALSO (the tool's page in docs/).
The output depends on nothing but the help text: same binary, same bytes."""
import os
import re
import subprocess
import sys

def roff(text):
    """Escapes text for roff: backslashes, and a leading dot or quote."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text.startswith((".", "'")):
        text = "\\&" + text
    return text


def parse(help_text):
    """(lead lines, usage, [(section, [(flags, description)])])."""
    lines = help_text.splitlines()
    lead, usage, sections = [], "", []
    i = 0
    while i < len(lines) and not lines[i].startswith("Usage:"):
        if lines[i].strip():
            lead.append(lines[i].strip())
        i += 1
    if i < len(lines):
        usage = lines[i][len("Usage:"):].strip()
        i += 1
    current = None
    for line in lines[i:]:
        if not line.strip():
            continue
        m = re.match(r"^(\S.*):$", line)
        if m:
            current = (m.group(1), [])
            sections.append(current)
            continue
        if current is None:
            lead.append(line.strip())
            continue
        # "  -o,--output TEXT REQUIRED   Pieces file ..." or a continuation
        # line indented to the description column.
        m = re.match(r"^ {2}(\S.*?)(?: {2,}(\S.*))?$", line)
        if m and not line.startswith(" " * 6):
            current[1].append([m.group(1).strip(), (m.group(2) or "").strip()])
        elif current[1]:
            current[1][-1][1] = (current[1][-1][1] + " " + line.strip()).strip()
    return lead, usage, sections


def page(name, version, help_text):
    lead, usage, sections = parse(help_text)
    # NAME: the lead's first clause.
    purpose = re.split(r"[;:]\s|\.\s|\.$", lead[0])[0] if lead else name
    out = [
        '.TH "%s" "1" "" "%s" "crackkit"' % (name.upper(), roff(version)),
        ".SH NAME",
        "%s \\- %s" % (roff(name), roff(purpose.rstrip("."))),
        ".SH SYNOPSIS",
        ".B %s" % roff(usage or name),
        ".SH DESCRIPTION",
    ]
    for para in lead:
        out += [roff(para), ".PP"]
    out.pop()
    for title, entries in sections:
        heading = {"Positionals": "ARGUMENTS", "Options": "OPTIONS", "Exit codes": "EXIT STATUS"}.get(title, title.upper())
        out.append(".SH %s" % roff(heading))
        for flags, desc in entries:
            out += [".TP", ".B %s" % roff(flags), roff(desc) if desc else ""]
    out += [
        ".SH SEE ALSO",
        "The crackkit documentation, docs/%s.md, and docs/formats.md for the files it reads and writes." % roff(name),
    ]
    return "\n".join(line for line in out if line != "") + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: manpage.py TOOL_BINARY OUT.1")
    binary, target = sys.argv[1], sys.argv[2]
    name = os.path.basename(binary)
    env = dict(os.environ, COLUMNS="200")
    help_text = subprocess.run([binary, "--help"], capture_output=True, text=True, check=True, env=env).stdout
    version = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True, env=env).stdout.strip()
    text = page(name, version, help_text)
    tmp = target + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, target)


if __name__ == "__main__":
    main()
