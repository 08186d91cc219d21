#!/usr/bin/env python3
"""Checks a log of the CoLa-B cell (test_scanner_cola_b.sh; ssm_logtool dump
JSON lines on stdin) against the scenario's geometry, beam by beam.

Usage: check_cola_b_scans.py SCENARIO.yaml
       check_cola_b_scans.py --hostile SUMMARY.json   (the fake_cola_b_server.py run)

Every scanner of the scenario speaks CoLa-B with noise_m 0 and dropout_prob
0, so each beam reads exactly what a ray from the scanner hits first among
the static circles and the mannequins' legs (a standing mannequin faces +x:
legs at (x, y -+ spacing/2)), 0 without a hit or outside [range_min,
range_max]. The expected range is computed here (ray against a circle,
written out below), at the simulator's beam angles (start + i x resolution);
every logged beam must be within 1 mm of it (the wire carries whole mm).
The angles the driver reports come from the telegram (1/10000 degree), so
they are checked against the scenario to that precision.

With --hostile: the driver published exactly the scans the fake server sent
as valid (by seq), each whole (every range 1000 + seq mm), and its HEALTH
counts exactly the malformed frames it sent.
"""
import json
import math
import sys

import yaml

TOL_M = 0.001
ANGLE_TOL_RAD = math.radians(0.5e-4) + 1e-9


def ray_circle(ox, oy, dx, dy, cx, cy, r):
    # |o + t d - c|^2 = r^2, |d| = 1: t = -b - sqrt(b^2 - k) when outside the circle.
    ocx, ocy = ox - cx, oy - cy
    b = ocx * dx + ocy * dy
    k = ocx * ocx + ocy * ocy - r * r
    if k <= 0:
        return None
    disc = b * b - k
    if disc < 0:
        return None
    t = -b - math.sqrt(disc)
    return t if t > 0 else None


def circles_of(scenario):
    out = [(o["x"], o["y"], o["r"]) for o in scenario["cell"].get("objects", []) if o["type"] == "circle"]
    for h in scenario.get("humans", []):
        assert len(h["path"]) == 1, "the check needs standing mannequins"
        p, half, r = h["path"][0], h["leg_spacing_m"] / 2, h["leg_radius_m"]
        out += [(p["x"], p["y"] - half, r), (p["x"], p["y"] + half, r)]
    return out


def expected_ranges(sc, circles):
    start = math.radians(sc.get("start_deg", -sc.get("fov_deg", 0) / 2))
    end = math.radians(sc.get("end_deg", sc.get("fov_deg", 0) / 2))
    step = math.radians(sc["resolution_deg"])
    n = round((end - start) / step) + 1
    yaw = math.radians(sc["yaw_deg"])
    rmin, rmax = sc.get("range_min_m", 0.05), sc["range_max_m"]
    out = []
    for i in range(n):
        a = yaw + start + i * step
        dx, dy = math.cos(a), math.sin(a)
        hits = [t for t in (ray_circle(sc["x"], sc["y"], dx, dy, *c) for c in circles) if t is not None]
        best = min(hits) if hits else None
        out.append(best if best is not None and rmin <= best <= rmax else 0.0)
    return start, step, out


def read_log(ids):
    scans = {sid: [] for sid in ids}
    health = {}
    for line in sys.stdin:
        ev = json.loads(line)
        ch = ev["channel"]
        if ch.startswith("SCAN_") and ch[5:] in scans:
            scans[ch[5:]].append(ev["msg"])
        elif ch == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
            health.setdefault(ev["msg"]["instance"], []).append(
                dict(zip(ev["msg"]["metric_names"], ev["msg"]["metric_values"])))
    return scans, health


def hostile(summary):
    scans, health = read_log(["fake"])
    seqs = [m["seq"] for m in scans["fake"]]
    print("published seqs", seqs, "; valid sent", summary["valid"])
    errors = [] if seqs == summary["valid"] else ["published scans are not exactly the valid ones"]
    for m in scans["fake"]:
        want = (1000 + m["seq"]) / 1000.0
        if m["nranges"] != summary["beams"] or any(abs(r - want) > 1e-6 for r in m["ranges_m"]):
            errors.append(f"seq {m['seq']}: {m['nranges']} beams, not all {want} m")
    hs = health.get("fake", [{}])
    malformed = max(h.get("malformed_telegrams", 0) for h in hs)
    print("HEALTH malformed_telegrams", malformed, "; malformed sent", summary["malformed"],
          "; garbage_bytes", max(h.get("garbage_bytes", 0) for h in hs))
    if malformed != summary["malformed"]:
        errors.append("HEALTH does not count the malformed frames")
    return errors


def geometry(scenario):
    circles = circles_of(scenario)
    scanners = {s["id"]: s for s in scenario["cell"]["scanners"]}
    scans, health = read_log(scanners)
    errors = []
    for sid, sc in scanners.items():
        start, step, want = expected_ranges(sc, circles)
        got = scans[sid]
        hits = sum(1 for r in want if r > 0)
        print(f"{sid}: {len(got)} scans, {len(want)} beams, {hits} expected echoes")
        if len(got) < 3 * sc["rate_hz"]:
            errors.append(f"{sid}: only {len(got)} scans")
            continue
        seqs = [m["seq"] for m in got]
        if any(b != a + 1 for a, b in zip(seqs, seqs[1:])):
            errors.append(f"{sid}: seq not consecutive")
        worst = 0.0
        for m in got:
            if m["nranges"] != len(want):
                errors.append(f"{sid}: seq {m['seq']}: {m['nranges']} beams, want {len(want)}")
                break
            if abs(m["angle_min_rad"] - start) > ANGLE_TOL_RAD or abs(m["angle_increment_rad"] - step) > ANGLE_TOL_RAD:
                errors.append(f"{sid}: angles {m['angle_min_rad']} {m['angle_increment_rad']}, want {start} {step}")
                break
            for i, (r, w) in enumerate(zip(m["ranges_m"], want)):
                if abs(r - w) > TOL_M:
                    errors.append(f"{sid}: seq {m['seq']} beam {i}: {r:.4f} m, want {w:.4f} m")
                    break
                worst = max(worst, abs(r - w))
        print(f"{sid}: largest range error {worst * 1000:.3f} mm over {len(got) * len(want)} beams")
        h = health.get(sid, [None])[-1]
        if not h or h.get("connected") != 1 or h.get("malformed_telegrams") != 0:
            errors.append(f"{sid}: last HEALTH {h}")
    return errors


def main():
    if sys.argv[1] == "--hostile":
        errors = hostile(json.load(open(sys.argv[2])))
    else:
        errors = geometry(yaml.safe_load(open(sys.argv[1])))
    for e in errors:
        print("FAIL:", e)
    sys.exit(1 if errors else 0)


main()
