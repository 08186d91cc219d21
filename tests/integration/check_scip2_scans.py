#!/usr/bin/env python3
"""Checks a log of test_scanner_scip2.sh part 1 (ssm_logtool dump JSON lines on stdin).

The left scanner of test_standing.yaml as a UST-10LX over SCIP 2.0: at
(-2.3, 0) facing +x, 1081 beams from -135 deg by 0.25 deg, 40 Hz, no noise,
no dropouts. The scene is static (columns, conveyor legs, the standing
mannequin's legs: the robot is not in the scanners' scene), so every beam's
range is computed here, by hand-written ray-circle intersection independent
of the simulator's ray caster, and each published range must be within 1 mm
(the emulator sends millimetres): the nearest hit at
d cos(a) - sqrt(r^2 - d^2 sin^2(a)), 0 when the ray hits nothing.
"""
import json
import math
import sys

CIRCLES = [(-2.5, 0.0, 0.15), (2.5, 0.0, 0.15),                          # columns
           (0.8, 1.5, 0.05), (1.6, 1.5, 0.05), (0.8, 2.1, 0.05), (1.6, 2.1, 0.05),  # conveyor legs
           (-1.0, 1.35, 0.06), (-1.0, 1.65, 0.06)]                          # mannequin legs
SCANNER = (-2.3, 0.0)
N_BEAMS = 1081
ANGLE_MIN = math.radians(-135.0)
STEP = math.radians(0.25)
RATE_HZ = 40.0
TOL_M = 0.001

errors = []


def fail(msg):
    errors.append(msg)
    print("FAIL:", msg)


def expected_range(bearing):
    """Nearest hit along the beam, 0 without one; None when it grazes a circle (ambiguous)."""
    best = 0.0
    for cx, cy, r in CIRCLES:
        dx, dy = cx - SCANNER[0], cy - SCANNER[1]
        d = math.hypot(dx, dy)
        a = bearing - math.atan2(dy, dx)
        along = d * math.cos(a)
        disc = r * r - (d * math.sin(a)) ** 2
        if along <= 0 or disc < -1e-6:
            continue
        if disc < 1e-6:
            return None
        hit = along - math.sqrt(disc)
        if best == 0.0 or hit < best:
            best = hit
    return best


expected = [expected_range(ANGLE_MIN + i * STEP) for i in range(N_BEAMS)]
hit_beams = sum(1 for e in expected if e)
print(f"expected: {hit_beams} beams with an echo, {sum(1 for e in expected if e is None)} grazing (not checked)")

evs, health = [], []
for line in sys.stdin:
    ev = json.loads(line)
    if ev["channel"] == "SCAN_left":
        evs.append((ev["utime"], ev["msg"]))
    elif ev["channel"] == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
        health.append(dict(zip(ev["msg"]["metric_names"], ev["msg"]["metric_values"])))

if len(evs) < 100:
    fail(f"only {len(evs)} scans")
    sys.exit(1)
t0 = evs[0][0]
evs = [e for e in evs if e[0] - t0 > 1_000_000]  # the first second: connection set-up
span_s = (evs[-1][0] - evs[0][0]) * 1e-6
rate = (len(evs) - 1) / span_s
print(f"{len(evs)} scans over {span_s:.2f} s = {rate:.2f} Hz")
if abs(rate - RATE_HZ) > 0.8:
    fail(f"rate {rate:.2f} Hz, want 40")
# Device clock in whole milliseconds: 25 ms apart, +- 1 ms of truncation.
dev = [m["device_utime"] for _, m in evs]
periods = sorted({b - a for a, b in zip(dev, dev[1:])})
if not all(24000 <= p <= 26000 for p in periods):
    fail(f"device periods {periods[:5]} us, want 25000 +- 1000")
seqs = [m["seq"] for _, m in evs]
if any(b != a + 1 for a, b in zip(seqs, seqs[1:])):
    fail("seq not consecutive")
# utime = measurement time: the block arrives after the 18.75 ms sweep (and the link takes that out).
lat = sorted((arr - m["utime"]) * 1e-6 for arr, m in evs)
print(f"log time - scan utime: min {lat[0]:.4f} median {lat[len(lat) // 2]:.4f} max {lat[-1]:.4f} s")
if not (0.016 <= lat[0] and lat[len(lat) // 2] <= 0.05):
    fail(f"scan utime is not the measurement time: min {lat[0]:.4f} median {lat[len(lat) // 2]:.4f}")
worst, bad = 0.0, 0
for _, m in evs:
    if m["nranges"] != N_BEAMS or abs(m["angle_min_rad"] - ANGLE_MIN) > 1e-9 or abs(m["angle_increment_rad"] - STEP) > 1e-9:
        fail(f"seq {m['seq']}: {m['nranges']} beams from {m['angle_min_rad']} by {m['angle_increment_rad']}")
        break
    for i, e in enumerate(expected):
        if e is None:
            continue
        err = abs(m["ranges_m"][i] - e)
        worst = max(worst, err)
        if err > TOL_M:
            bad += 1
            if bad <= 5:
                fail(f"seq {m['seq']} beam {i}: {m['ranges_m'][i]:.4f} m, want {e:.4f}")
print(f"ranges: worst error {worst * 1000:.3f} mm over {len(evs)} scans x {N_BEAMS} beams; {bad} beyond 1 mm")
if bad:
    fail(f"{bad} ranges beyond 1 mm")

if not health:
    fail("no HEALTH from scanner_driver")
else:
    last = health[-1]
    print("last HEALTH: " + ", ".join(f"{k}={'null' if v is None else format(v, 'g')}" for k, v in sorted(last.items())))
    if last.get("connected") != 1 or last.get("malformed_telegrams") != 0 or last.get("reconnects") != 0:
        fail(f"HEALTH says connected={last.get('connected')} malformed={last.get('malformed_telegrams')}")
sys.exit(1 if errors else 0)
