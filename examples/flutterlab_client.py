"""A small client for the flutterlab REST API, standard library only.

    from flutterlab_client import Client
    c = Client("http://127.0.0.1:8080")
    job = c.submit({"preset": "fig4", "overrides": {"flow.aero_model": "theodorsen"}}, label="try 1")
    job = c.wait(job["id"], on_progress=print)      # follows the job's event stream
    result = c.result(job["id"])                     # the result document (or csv=True for CSV)
    fs = c.full_scale(job["id"], preset="paper")     # hinge moment, power, frequencies at full scale

Every error the server answers raises ApiError, which carries the problem document (status,
message, and the field to blame).
"""
import json
import urllib.error
import urllib.request


class ApiError(Exception):
    """An answer with status >= 400: `status`, `problem` (the RFC 9457 document) and `field`."""

    def __init__(self, status, problem):
        self.status = status
        self.problem = problem if isinstance(problem, dict) else {"message": str(problem)}
        self.field = self.problem.get("field") or None
        super().__init__(f"{status}: {self.problem.get('message') or self.problem.get('detail')}"
                         + (f" (field {self.field})" if self.field else ""))


class Client:
    def __init__(self, base_url="http://127.0.0.1:8080", token=None, timeout=60):
        self.base = base_url.rstrip("/")
        self.token = token
        self.timeout = timeout

    def _request(self, method, path, body=None, accept="application/json"):
        headers = {"Accept": accept}
        data = None
        if method == "POST":
            headers["Content-Type"] = "application/json"
            data = json.dumps({} if body is None else body).encode()
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        req = urllib.request.Request(self.base + path, data=data, headers=headers, method=method)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as r:
                text = r.read().decode()
                return json.loads(text) if accept == "application/json" else text
        except urllib.error.HTTPError as e:
            text = e.read().decode(errors="replace")
            try:
                problem = json.loads(text)
            except ValueError:
                problem = {"message": text}
            raise ApiError(e.code, problem) from None

    def submit(self, case, label=None):
        """Queues a case document (or {"preset": ..., "overrides": ...}); returns the job."""
        doc = dict(case)
        if label:
            doc["label"] = label
        return self._request("POST", "/v1/jobs", doc)

    def job(self, job_id):
        return self._request("GET", f"/v1/jobs/{job_id}")

    def wait(self, job_id, on_progress=None):
        """Follows the job's Server-Sent Events until it ends; returns the final job document."""
        req = urllib.request.Request(f"{self.base}/v1/jobs/{job_id}/events", headers={"Accept": "text/event-stream"})
        event, final = None, None
        with urllib.request.urlopen(req, timeout=self.timeout) as stream:
            for raw in stream:
                line = raw.decode().rstrip("\r\n")
                if line.startswith("event: "):
                    event = line[7:]
                elif line.startswith("data: "):
                    data = json.loads(line[6:])
                    if event == "progress" and on_progress:
                        on_progress(data["progress"])
                    elif event == "state":
                        final = data
        return final or self.job(job_id)

    def result(self, job_id, csv=False, table=None):
        path = f"/v1/jobs/{job_id}/result" + (f"?table={table}" if table else "")
        return self._request("GET", path, accept="text/csv" if csv else "application/json")

    def full_scale(self, job_id, preset=None, **condition):
        """The job at full scale: preset="paper", or a condition such as chord_ft=10, altitude_ft=0."""
        body = {"preset": preset} if preset else {"full_scale": condition}
        return self._request("POST", f"/v1/jobs/{job_id}/full-scale", body)

    def scaling(self, operation, request):
        return self._request("POST", f"/v1/scaling/{operation}", request)
