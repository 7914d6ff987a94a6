#!/usr/bin/env python3
"""Every option `flutterlab serve --help` names has a row in the options tables of docs/service.md
or docs/cluster.md (its default, unit and range): an option added to the server and not to the docs
fails here.   serve_options_documented.py FLUTTERLAB SOURCE_DIR"""
import pathlib
import re
import subprocess
import sys


def main() -> int:
    binary, source = sys.argv[1], pathlib.Path(sys.argv[2])
    help_text = subprocess.run([binary, "serve", "--help"], capture_output=True, text=True, check=True).stdout
    options = sorted(set(re.findall(r"(?<![\w-])(--[a-z][a-z-]*)", help_text)))
    if len(options) < 10:
        print(f"found only {options} in `serve --help`; has its format changed?")
        return 1
    rows = ""
    for doc in ("docs/service.md", "docs/cluster.md"):
        rows += "\n".join(line for line in (source / doc).read_text().splitlines() if line.startswith("| `--"))
    table_options = set(re.findall(r"`(--[a-z][a-z-]*)", rows))
    missing = [o for o in options if o not in table_options]
    for o in missing:
        print(f"{o}: in `flutterlab serve --help` but in no options table of docs/service.md or docs/cluster.md")
    print(f"{len(options) - len(missing)} of {len(options)} options documented")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
