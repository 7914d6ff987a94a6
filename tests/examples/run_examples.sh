#!/usr/bin/env bash
# The examples/ clients against a live `flutterlab serve` (label examples): the README's three tasks
# as Python scripts (scale_paper_model.py, fig4_full_scale.py, flutter_boundary.py) and with curl
# (three_tasks.sh), and the client module (errors as ApiError with the problem document, results as
# JSON and CSV, a table, full scale). The flutter boundary runs at one Mach number here (0.8) to
# stay short. Usage: run_examples.sh path/to/flutterlab path/to/examples
set -euo pipefail
flutterlab="$1"
examples="$2"
data="$(mktemp -d)"
out="$(mktemp)"
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -rf "$data" "$out" "$out.err"' EXIT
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

# 3. Task 1 in Python: the paper's worked example (12.4 Hz -> 2.067 Hz, 11.4 lb -> 2,462 lb).
printed="$(python3 scale_paper_model.py "$url")"
echo "$printed"
grep -q "full-scale mass x 216" <<<"$printed"
grep -q "full scale pitch_frequency_hz = 2.067" <<<"$printed"
grep -q "full scale weight_lb = 2462" <<<"$printed"
grep -q "pitch_frequency_hz: computed 2.067, paper printed 2.06" <<<"$printed"

# 4. Task 3 in Python: one Mach number of the boundary; the table printed and as CSV.
printed="$(python3 flutter_boundary.py "$url" 0.8 2>/dev/null)"
echo "$printed"
grep -q "^mach,flutter_ubar,flutter_frequency_ratio" <<<"$printed"
# The pitch-plunge flutter (Ubar 2.33, frequency ratio 0.44 on the coarse mesh), not a fit of
# round-off: the request has no initial disturbance, so the search's trials start from 1 deg.
grep -Eq "^ +0\.8000 +2\.[0-9]{4} +0\.4[0-9]{3}$" <<<"$printed"

# 5. The three tasks with curl (the same server: task 3's case is computed already, task 2's too).
printed="$(bash three_tasks.sh "$url" theodorsen 0.8 2>/dev/null)"
echo "$printed"
grep -q "omega_alpha 2.067 Hz, weight 2462.4 lb" <<<"$printed"
grep -q "suppressed " <<<"$printed"
grep -q "average power [0-9.]* hp/ft" <<<"$printed"
grep -q "^mach,flutter_ubar" <<<"$printed"
grep -Eq "^0\.8(0*)?,[0-9.]+," <<<"$printed"
# and its errors: a refused request fails the script with the problem document on stderr
if bash three_tasks.sh "http://127.0.0.1:$port/nowhere" 2>"$out.err" >/dev/null; then
  echo "three_tasks.sh succeeded against a wrong URL" >&2
  exit 1
fi
grep -q '"status"' "$out.err"

# 6. The client's result as JSON, a table as CSV, and full scale with a condition.
python3 - "$url" <<'PY'
import sys
from flutterlab_client import Client, ApiError
c = Client(sys.argv[1])
job = c.submit({"preset": "fig4", "overrides": {"flow.aero_model": "theodorsen"}}, label="client checks")
job = c.wait(job["id"])
assert job["state"] == "succeeded", job
doc = c.result(job["id"])
assert doc["kind"] == "closed_loop" and "suppressed" in doc["summary"] and len(doc["history"]["tbar"]) > 100, doc.keys()
samples = c.result(job["id"], csv=True, table="samples")
assert samples.splitlines()[0].split(",")[0] and len(samples.splitlines()) > 24, samples[:80]
fs = c.full_scale(job["id"], chord_ft=10, altitude_ft=0)
assert fs["frequencies"]["pitch_hz"] > 0, fs
try:
    c.full_scale(job["id"], chord_ft=-1, altitude_ft=0)
    raise SystemExit("a negative chord was accepted")
except ApiError as e:
    assert e.status == 422 and e.field and "chord" in e.field and e.problem["status"] == 422, (e.status, e.field)
try:
    c.result(999999)
    raise SystemExit("a missing job had a result")
except ApiError as e:
    assert e.status == 404 and e.problem.get("status") == 404, e.problem
print("client result and error checks passed")
PY
echo "6 passed, 0 failed"
