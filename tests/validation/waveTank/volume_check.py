"""The water volume change over a vof run (the log's last 'relative change since the start' line) against a
tolerance; exits non-zero beyond it or when the log has no such line.
    volume_check.py <log.vof> <tolerance>"""
import re
import sys

changes = [float(m.group(1)) for m in re.finditer(r"relative change since the start = (\S+)", open(sys.argv[1]).read())]
tol = float(sys.argv[2])
if not changes:
    sys.exit(f"FAIL: {sys.argv[1]} has no phase-volume lines")
print(f"water volume change over the run: {changes[-1]:.3g} (tolerance {tol:g})")
sys.exit(0 if abs(changes[-1]) < tol else "FAIL: water volume")
