#!/usr/bin/env python3
"""Checks a log of test_standing.yaml (ssm_logtool dump JSON lines on stdin).

Expected values are computed here from the scenario geometry by hand-written
formulas (ray against a circle), independent of the simulator's ray caster:

  mannequin centre (-1.0, 1.5), rigid legs r = 0.06 m, spacing 0.3 m side by
  side across its heading (+x): leg centres (-1.0, 1.35) and (-1.0, 1.65).
  left  scanner (-2.3, 0) yaw   0: legs at bearing 46.08 deg, 1.874 m
                                   and 51.77 deg, 2.101 m (centre distances)
  right scanner ( 2.3, 0) yaw 180: legs at bearing -22.25 deg, 3.566 m
                                   and -26.57 deg, 3.690 m
  The beam nearest a leg's bearing hits it at range  d cos(a) - sqrt(r^2 - d^2 sin^2(a))
  (a = beam bearing - leg bearing); noise sigma 0.01 m.
"""
import json
import math
import sys

SIGMA = 0.01
LEGS = [(-1.0, 1.35), (-1.0, 1.65)]
LEG_R = 0.06
SCANNERS = {"left": (-2.3, 0.0, 0.0), "right": (2.3, 0.0, math.pi)}
N_BEAMS = 1081
ANGLE_MIN = math.radians(-135.0)
STEP = math.radians(0.25)
RATE_HZ = 25.0
LATENCY_S = 0.2

errors = []


def fail(msg):
    errors.append(msg)
    print("FAIL:", msg)


def leg_in_scanner(scanner, leg):
    sx, sy, yaw = SCANNERS[scanner]
    dx, dy = leg[0] - sx, leg[1] - sy
    x = math.cos(-yaw) * dx - math.sin(-yaw) * dy
    y = math.sin(-yaw) * dx + math.cos(-yaw) * dy
    return math.hypot(x, y), math.atan2(y, x)


def beam_range(d, bearing, beam_bearing):
    a = beam_bearing - bearing
    disc = LEG_R ** 2 - (d * math.sin(a)) ** 2
    return None if disc < 0 else d * math.cos(a) - math.sqrt(disc)


scans = {"left": [], "right": []}
health = []
for line in sys.stdin:
    ev = json.loads(line)
    ch = ev["channel"]
    if ch.startswith("SCAN_") and ch[5:] in scans:
        scans[ch[5:]].append((ev["utime"], ev["msg"]))
    elif ch == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
        health.append(ev["msg"])

for sid, evs in scans.items():
    if len(evs) < 100:
        fail(f"{sid}: only {len(evs)} scans")
        continue
    # Skip the first second (connection set-up), use the rest.
    t0 = evs[0][0]
    evs = [e for e in evs if e[0] - t0 > 1_000_000]
    span_s = (evs[-1][0] - evs[0][0]) * 1e-6
    rate = (len(evs) - 1) / span_s
    print(f"{sid}: {len(evs)} scans over {span_s:.2f} s = {rate:.2f} Hz")
    if abs(rate - RATE_HZ) > 0.5:
        fail(f"{sid}: rate {rate:.2f} Hz, want 25 +- 0.5")
    # Device-clock periods: exactly 40 ms apart.
    dev = [m["device_utime"] for _, m in evs]
    periods = {b - a for a, b in zip(dev, dev[1:])}
    if not all(abs(p - 40000) <= 1 for p in periods):
        fail(f"{sid}: device periods {sorted(periods)[:5]}... us, want 40000")
    seqs = [m["seq"] for _, m in evs]
    if any(b != a + 1 for a, b in zip(seqs, seqs[1:])):
        fail(f"{sid}: seq not consecutive")
    lat = sorted((arr - m["utime"]) * 1e-6 for arr, m in evs)
    med_lat = lat[len(lat) // 2]
    print(f"{sid}: log time - scan utime: min {lat[0]:.4f} median {med_lat:.4f} max {lat[-1]:.4f} s")
    if not (LATENCY_S - 0.005 <= lat[0] and med_lat <= LATENCY_S + 0.03):
        fail(f"{sid}: scan utime is not the measurement time (latency_s {LATENCY_S}): min {lat[0]:.4f} median {med_lat:.4f}")
    for _, m in evs:
        if m["nranges"] != N_BEAMS or len(m["ranges_m"]) != N_BEAMS:
            fail(f"{sid}: seq {m['seq']} has {m['nranges']} beams")
            break
        if abs(m["angle_min_rad"] - ANGLE_MIN) > 1e-9 or abs(m["angle_increment_rad"] - STEP) > 1e-9:
            fail(f"{sid}: angles {m['angle_min_rad']} {m['angle_increment_rad']}")
            break
        if m["scanner_id"] != sid:
            fail(f"{sid}: scanner_id {m['scanner_id']}")
            break
    for leg in LEGS:
        d, bearing = leg_in_scanner(sid, leg)
        beam = round((bearing - ANGLE_MIN) / STEP)
        expected = beam_range(d, bearing, ANGLE_MIN + beam * STEP)
        got = [m["ranges_m"][beam] for _, m in evs]
        echoes = [r for r in got if r > 0]
        outside = [r for r in echoes if abs(r - expected) > 3 * SIGMA]
        med = sorted(echoes)[len(echoes) // 2]
        # Bearing: per scan, the centre of the beams within 3 deg that hit the leg
        # (range between d - r and d, +- 4 sigma); the median over the scans.
        centres = []
        for _, m in evs:
            hits = [i for i in range(beam - 12, beam + 13)
                    if d - LEG_R - 4 * SIGMA < m["ranges_m"][i] < d + 4 * SIGMA]
            if hits:
                centres.append(ANGLE_MIN + STEP * sum(hits) / len(hits))
        centre = sorted(centres)[len(centres) // 2] if centres else float("nan")
        print(f"{sid}: leg {leg}: bearing {math.degrees(bearing):.3f} deg (beam {beam}), expected {expected:.4f} m, "
              f"median {med:.4f} m, {len(outside)}/{len(echoes)} beyond 3 sigma, {len(got) - len(echoes)} dropouts, "
              f"hit beams centred at {math.degrees(centre):.3f} deg")
        if abs(med - expected) > SIGMA:
            fail(f"{sid}: leg {leg}: median {med:.4f} m, want {expected:.4f} +- {SIGMA}")
        # 3 sigma holds 99.73 % (0.5 expected beyond it in ~170 scans): allow
        # max(3, 1 %), none beyond 5 sigma, and few dropouts (they read 0).
        if len(outside) > max(3, 0.01 * len(echoes)) or len(echoes) < 0.97 * len(got):
            fail(f"{sid}: leg {leg}: {len(outside)} of {len(echoes)} echoes beyond 3 sigma")
        if any(abs(r - expected) > 5 * SIGMA for r in echoes):
            fail(f"{sid}: leg {leg}: an echo beyond 5 sigma")
        if not abs(centre - bearing) <= STEP:
            fail(f"{sid}: leg {leg}: hit beams centred at {math.degrees(centre):.3f} deg, want {math.degrees(bearing):.3f}")

drivers = {}
for h in health:
    drivers.setdefault(h["instance"], []).append(dict(zip(h["metric_names"], h["metric_values"])))
for sid in scans:
    hs = drivers.get(sid, [])
    if not hs:
        fail(f"no HEALTH from scanner_driver {sid}")
        continue
    last = hs[-1]
    # A metric that is not a number (NaN, infinity) is null in the dump (docs/json.md).
    print(f"{sid}: last HEALTH: " + ", ".join(f"{k}={'null' if v is None else format(v, 'g')}"
                                             for k, v in sorted(last.items())))
    if last.get("connected") != 1 or last.get("malformed_telegrams") != 0 or last.get("reconnects") != 0:
        fail(f"{sid}: HEALTH says connected={last.get('connected')} malformed={last.get('malformed_telegrams')}")
    # One HEALTH period (0.2 s) holds 4-6 scans; the mean over the run is 25 Hz.
    rates = [h["scans_published_rate_hz"] for h in hs[5:-1] if "scans_published_rate_hz" in h]
    mean_rate = sum(rates) / max(1, len(rates))
    print(f"{sid}: HEALTH scans_published_rate_hz mean {mean_rate:.2f} over {len(rates)} reports")
    if abs(mean_rate - RATE_HZ) > 1.0:
        fail(f"{sid}: HEALTH scan rate {mean_rate:.2f} Hz")

sys.exit(1 if errors else 0)
