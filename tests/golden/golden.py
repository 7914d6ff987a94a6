#!/usr/bin/env python3
"""The same output, to the bit: a fixed set of cases against files recorded from main (issue 20).

    tests/golden/golden.py check  build/server/flutterlab [tests/golden]   # ctest golden.results_unchanged
    tests/golden/golden.py record build/server/flutterlab [tests/golden]   # rewrites tests/golden/*.json

Each case of tests/golden/cases.json runs the `flutterlab` executable (`run`, `scale`, or an input
that must be refused) and its answer is compared with tests/golden/<name>.json EXACTLY:

- JSON output (stdout, `run --out`'s result.json, an error document on stderr) in canonical form:
  keys sorted, every number printed with Python's repr (the shortest text that reads back as the
  same double, so equal text is equal bits), strings as they are.
- Every other file that `run --out DIR` writes (the CSV files, flow.vtk, flow.pvd, flow_NNN.vts) by
  its SHA-256, i.e. byte for byte; text output (`scale full-scale` without --json) as it is.
- The exit code.

The only fields left out are those that legitimately vary from one build or run to the next:
  - `engine_version` at the top level of a JSON document (a run result: the version and git commit
    of the build, EXCLUDED below);
  - the same version in the header line of flow.vtk ("flutterlab 0.1.0+<commit>"), replaced by
    "flutterlab <engine_version>" before the file is hashed (VERSION_TEXT below).
Nothing else of an answer varies between runs (no wall-clock time is in a result or a file).

Record only from the code whose output is the reference (the golden files of this commit were
recorded from main at 013228e, before the restructuring of issue 20), and say in the commit why a
recorded file changed. The whole set runs in about 15-30 s on the 2-core machine (the Euler cases are
on the coarse mesh with short trial responses).
"""
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

EXCLUDED = {"engine_version"}  # removed from the top level of every JSON document compared
VERSION_TEXT = re.compile(rb"flutterlab [0-9]+\.[0-9]+\.[0-9]+\+[0-9a-zA-Z]+")  # in flow.vtk's header


def canonical(value):
    """Sorted keys, numbers as repr (round-trip exact); top-level EXCLUDED keys removed."""
    if isinstance(value, dict):
        value = {k: v for k, v in value.items() if k not in EXCLUDED}
    return value


def dumps(value, indent=""):
    """Canonical text: sorted keys, one key a line, a list of plain values on one line."""
    def plain(v):
        return json.dumps(v, sort_keys=True, ensure_ascii=False, allow_nan=True)
    if isinstance(value, dict) and value:
        inner = indent + " "
        items = [f"{inner}{plain(k)}: {dumps(value[k], inner)}" for k in sorted(value)]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value):
        inner = indent + " "
        return "[\n" + ",\n".join(inner + dumps(v, inner) for v in value) + "\n" + indent + "]"
    return plain(value)


def as_json_or_text(text):
    try:
        return {"json": canonical(json.loads(text))}
    except ValueError:
        return {"text": text}


def run_case(flutterlab, case, work):
    for name, doc in case.get("write", {}).items():
        with open(os.path.join(work, name), "w", encoding="utf-8") as f:
            json.dump(doc, f)
    argv = [flutterlab] + [a.replace("{work}", work) for a in case["argv"]]
    out_dir = None
    if case.get("out"):
        out_dir = os.path.join(work, case["name"])
        argv += ["--out", out_dir]
    stdin = json.dumps(case["stdin"]) if "stdin" in case else None
    if case.get("tty"):  # what a person sees on a terminal: script(1) gives the command a pty
        argv = ["script", "-q", "-e", "-c", " ".join(shlex.quote(a) for a in argv), "/dev/null"]
        stdin = stdin or ""
    p = subprocess.run(argv, input=stdin, capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, COLUMNS="100", LINES="40", TERM="dumb"))
    answer = {"exit_code": p.returncode}
    if p.stdout:
        answer["stdout"] = as_json_or_text(p.stdout)
    if p.stderr:
        answer["stderr"] = as_json_or_text(p.stderr)
    if out_dir and os.path.isdir(out_dir):
        files = {}
        for name in sorted(os.listdir(out_dir)):
            path = os.path.join(out_dir, name)
            if name == "result.json":
                with open(path, encoding="utf-8") as f:
                    files[name] = canonical(json.load(f))
            else:
                with open(path, "rb") as f:
                    data = VERSION_TEXT.sub(b"flutterlab <engine_version>", f.read())
                files[name] = "sha256:" + hashlib.sha256(data).hexdigest()
        answer["files"] = files
        if answer.get("stdout") == {"json": files.get("result.json")}:
            answer["stdout"] = "the same as files/result.json"
    return answer


def first_difference(a, b, path="$"):
    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} {json.dumps(a)[:120]} != {type(b).__name__} {json.dumps(b)[:120]}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k}: only in the {'recorded' if k in a else 'new'} answer"
            d = first_difference(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} items recorded, {len(b)} now"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{path}[{i}]")
            if d:
                return d
        return None
    if a != b or repr(a) != repr(b):
        return f"{path}: recorded {json.dumps(a)[:200]}, now {json.dumps(b)[:200]}"
    return None


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[1] not in ("check", "record"):
        print(__doc__, file=sys.stderr)
        return 2
    mode, flutterlab = sys.argv[1], os.path.abspath(sys.argv[2])
    golden = sys.argv[3] if len(sys.argv) == 4 else os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(golden, "cases.json"), encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    failed = 0
    with tempfile.TemporaryDirectory(prefix="flutterlab-golden-") as work:
        for case in cases:
            answer = run_case(flutterlab, case, work)
            path = os.path.join(golden, case["name"] + ".json")
            text = dumps(answer) + "\n"
            if mode == "record":
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
                print(f"recorded {case['name']} (exit {answer['exit_code']})")
                continue
            try:
                with open(path, encoding="utf-8") as f:
                    recorded_text = f.read()
            except FileNotFoundError:
                print(f"FAIL {case['name']}: no recorded file {path} (golden.py record)")
                failed += 1
                continue
            if recorded_text == text:
                print(f"ok   {case['name']}")
                continue
            failed += 1
            d = first_difference(json.loads(recorded_text), json.loads(text))
            print(f"FAIL {case['name']}: {d or 'the text differs'}")
    if mode == "check":
        print(f"{len(cases) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
