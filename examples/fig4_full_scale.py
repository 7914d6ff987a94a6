"""Run the paper's Fig. 4 closed loop and take it to full scale: submit, follow, convert.

    python3 examples/fig4_full_scale.py [http://127.0.0.1:8080] [theodorsen|euler]
"""
import sys

from flutterlab_client import Client

server = sys.argv[1] if len(sys.argv) > 1 else "http://127.0.0.1:8080"
aero = sys.argv[2] if len(sys.argv) > 2 else "theodorsen"
c = Client(server)
job = c.submit({"preset": "fig4", "overrides": {"flow.aero_model": aero}}, label="fig4 full scale")
job = c.wait(job["id"], on_progress=lambda p: print(f"  {100 * p['fraction']:5.1f} % {p['stage']}", file=sys.stderr))
if job["state"] != "succeeded":
    sys.exit(f"job {job['id']} {job['state']}: {job['error']}")
fs = c.full_scale(job["id"], preset="paper")
peak, avg = fs["peaks"]["hinge_moment_lbf_ft_per_ft"], fs["average_power"]
print(f"Fig. 4 ({aero}) at sea level, 10-ft chord: omega_alpha {fs['frequencies']['pitch_hz']:.2f} Hz")
print(f"  peak hinge moment {peak['value']:.0f} lbf ft/ft at {peak['t_s']:.2f} s")
print(f"  average power {avg['hp_per_ft']:.3f} hp/ft over tbar {fs['window_tbar'][0]:.1f}-{fs['window_tbar'][1]:.1f}"
      f" (paper: 0.164 hp/ft over 16.6-28)")
