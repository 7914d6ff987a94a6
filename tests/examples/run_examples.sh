#!/usr/bin/env bash
# The examples/ clients against a live `flutterlab serve` (label examples): the Fig. 4 script
# (submit, follow the event stream, full scale at the paper's condition) and the client module's
# errors. Usage: run_examples.sh path/to/flutterlab path/to/examples
set -euo pipefail
flutterlab="$1"
examples="$2"
data="$(mktemp -d)"
out="$(mktemp)"
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -rf "$data" "$out"' EXIT
"$flutterlab" serve --port 0 --data "$data" --no-web > "$out" 2>/dev/null &
pid=$!
for _ in $(seq 100); do [[ -s "$out" ]] && break; sleep 0.05; done
port="$(python3 -c 'import json,sys; print(json.loads(open(sys.argv[1]).readline())["port"])' "$out")"
url="http://127.0.0.1:$port"
cd "$examples"

# 1. The Fig. 4 script: its three lines, the paper's omega_alpha (9.92 Hz at M 0.85, Ubar 3,
#    a = 1100 ft/s, 10-ft chord) and the paper's average beside this run's.
printed="$(python3 fig4_full_scale.py "$url" theodorsen 2>/dev/null)"
echo "$printed"
grep -q "omega_alpha 9.92 Hz" <<<"$printed"
grep -q "peak hinge moment [0-9]* lbf ft/ft" <<<"$printed"
grep -q "paper: 0.164 hp/ft" <<<"$printed"

# 2. The client module: an invalid case raises ApiError naming the field; the labelled job is
#    listed under its label; a result comes as CSV.
python3 - "$url" <<'PY'
import sys, json, urllib.request
from flutterlab_client import Client, ApiError
c = Client(sys.argv[1])
try:
    c.submit({"kind": "steady", "flow": {"mach": 7}})
    raise SystemExit("an invalid case was accepted")
except ApiError as e:
    assert e.status == 422 and e.field == "flow.mach", (e.status, e.field)
jobs = json.load(urllib.request.urlopen(sys.argv[1] + "/v1/jobs?label=fig4%20full%20scale"))["jobs"]
assert len(jobs) == 1 and jobs[0]["state"] == "succeeded", jobs
csv = c.result(jobs[0]["id"], csv=True)
assert csv.startswith("tbar,"), csv[:40]
print("client checks passed")
PY
echo "2 passed, 0 failed"
