#!/usr/bin/env python3
"""Checks of tests/integration/test_bridge_*.sh on a log dumped by
`ssm_logtool dump` (one JSON object per event). Each check prints what it
measured and exits non-zero with the reason when it fails. Several checks
may be given at once, separated by "," tokens.

  bridge_check.py LOG.jsonl circles
  bridge_check.py LOG.jsonl stop       T_US REACTION_S DECEL_M_S2   (STOP at T_US)
  bridge_check.py LOG.jsonl silence    T_US REACTION_S DECEL_M_S2 TIMEOUT_S  (last monitor command at T_US)
  bridge_check.py LOG.jsonl rest_between T_US LO_S HI_S DECEL_M_S2  (at rest LO..HI s after T_US)
  bridge_check.py LOG.jsonl stays_stopped FROM_US TO_US
  bridge_check.py LOG.jsonl moving     FROM_US TO_US
  bridge_check.py LOG.jsonl paused_after T_US MAX_S OFFSET_US FROM_US
      (ROBOT_CIRCLES motion_state of the messages logged from FROM_US on, stamps minus OFFSET_US: running
       until T_US, PAUSED at most MAX_S after T_US; their stamps minus OFFSET_US within 50 ms of the log's clock)
  bridge_check.py LOG.jsonl health     NAME MIN [PROCESS]  (last HEALTH metric NAME of PROCESS >= MIN)
  bridge_check.py LOG.jsonl health_max NAME MAX [PROCESS]  (... <= MAX); PROCESS default robot_bridge
"""
import bisect
import json
import sys

TOLERANCE = 0.10  # 10 %, as the issue asks
REST_M_S = 1e-6


def load(path):
    truth, circles, health = [], [], []
    with open(path) as f:
        for line in f:
            ev = json.loads(line)
            m = ev.get("msg")
            if m is None:
                continue
            if ev["channel"] == "GROUND_TRUTH":
                truth.append((m["utime"], m["tcp_x_m"], m["tcp_y_m"], m["tcp_speed_m_s"]))
            elif ev["channel"] == "ROBOT_CIRCLES":
                m["_log_utime"] = ev["utime"]  # when the logger received it (its own, real clock)
                circles.append(m)
            elif ev["channel"] == "HEALTH":
                health.append(m)
    truth.sort()
    if len(truth) < 100:
        sys.exit(f"FAIL: only {len(truth)} GROUND_TRUTH samples in the log")
    return truth, circles, health


def fail(why):
    print("FAIL: " + why)
    sys.exit(1)


def at(truth, t_us):
    """TCP x, y and speed linearly interpolated at t_us."""
    times = [s[0] for s in truth]
    i = bisect.bisect_left(times, t_us)
    if i <= 0 or i >= len(truth):
        fail(f"time {t_us} outside the ground truth [{times[0]}, {times[-1]}]")
    (t0, x0, y0, v0), (t1, x1, y1, v1) = truth[i - 1], truth[i]
    w = (t_us - t0) / (t1 - t0)
    return x0 + w * (x1 - x0), y0 + w * (y1 - y0), v0 + w * (v1 - v0)


def rest_after(truth, t_us, decel):
    """When and where the TCP comes to rest after t_us: the last moving sample
    plus its remaining braking (v / a), so that the 10 ms sampling of the
    ground truth does not limit the measurement."""
    last_moving = None
    for s in truth:
        if s[0] < t_us:
            continue
        if s[3] > REST_M_S:
            last_moving = s
        elif last_moving is not None:
            t, x, _, v = last_moving
            return t + v / decel * 1e6, x, s
    fail(f"the TCP did not come to rest after {t_us}")


def check_stop(truth, t_us, reaction, decel, delay_s=0.0, what="STOP"):
    x0, _, v0 = at(truth, t_us)
    if v0 < 0.1:
        fail(f"the TCP was not moving at the {what} (speed {v0:.3f} m/s)")
    t_rest_us, _, rest = rest_after(truth, t_us, decel)
    x_rest = rest[1]
    # Constant speed through the delay and the reaction time, then v^2 / (2a).
    want_d = v0 * (delay_s + reaction) + v0 * v0 / (2 * decel)
    want_t = delay_s + reaction + v0 / decel
    got_d = abs(x_rest - x0)
    got_t = (t_rest_us - t_us) / 1e6
    print(f"{what}: v0 {v0:.3f} m/s at x {x0:.4f}; rest at x {x_rest:.4f}: travelled {got_d:.4f} m "
          f"(want {want_d:.4f}), stopped after {got_t:.4f} s (want {want_t:.4f})")
    if abs(got_d - want_d) > TOLERANCE * want_d:
        fail(f"stopping distance {got_d:.4f} m is not within 10% of {want_d:.4f} m")
    if abs(got_t - want_t) > TOLERANCE * want_t:
        fail(f"stopping time {got_t:.4f} s is not within 10% of {want_t:.4f} s")


def main():
    # Several checks in one run (python starts slowly on a loaded machine),
    # separated by "," tokens; the first failure ends the run.
    path, rest = sys.argv[1], sys.argv[2:]
    data = load(path)
    while rest:
        n = rest.index(",") if "," in rest else len(rest)
        run_check(data, rest[0], rest[1:n])
        rest = rest[n + 1:]


def run_check(data, check, args):
    truth, circles, health = data
    if check == "circles":
        worst, n = 0.0, 0
        for m in circles:
            tool = next((c for c in m["circles"] if c["name"] == "tool"), None)
            if tool is None:
                fail("a ROBOT_CIRCLES message has no tool circle")
            if not truth[0][0] < m["utime"] < truth[-1][0]:
                continue
            x, y, _ = at(truth, m["utime"])
            worst = max(worst, ((tool["x_m"] - x) ** 2 + (tool["y_m"] - y) ** 2) ** 0.5)
            n += 1
        moving = sum(1 for m in circles if abs(m["circles"][0]["vx_m_s"]) > 0.4)
        print(f"circles: {n} ROBOT_CIRCLES compared with GROUND_TRUTH, worst tool error {worst * 1000:.2f} mm, "
              f"{moving} while moving at > 0.4 m/s")
        if n < 200 or moving < 100:
            fail("too few ROBOT_CIRCLES (or none while moving)")
        if worst > 0.01:
            fail(f"tool circle is {worst * 1000:.2f} mm from the true TCP (> 10 mm)")
    elif check == "stop":
        check_stop(truth, int(args[0]), float(args[1]), float(args[2]))
    elif check == "silence":
        check_stop(truth, int(args[0]), float(args[1]), float(args[2]), delay_s=float(args[3]),
                   what="monitor silence")
    elif check == "rest_between":
        # At rest between LO_S and HI_S after T_US (bounds when the cause's
        # exact time is not known, e.g. the controller's watchdog).
        t_us, lo, hi, decel = int(args[0]), float(args[1]), float(args[2]), float(args[3])
        _, _, v0 = at(truth, t_us)
        if v0 < 0.1:
            fail(f"the TCP was not moving at {t_us} (speed {v0:.3f} m/s)")
        t_rest_us, _, _ = rest_after(truth, t_us, decel)
        got = (t_rest_us - t_us) / 1e6
        print(f"rest_between: at rest {got:.4f} s after {t_us} (want {lo:.4f}..{hi:.4f})")
        if not lo <= got <= hi:
            fail(f"came to rest {got:.4f} s after, not in [{lo:.4f}, {hi:.4f}]")
    elif check in ("stays_stopped", "moving"):
        lo, hi = int(args[0]), int(args[1])
        speeds = [s[3] for s in truth if lo <= s[0] <= hi]
        if len(speeds) < 0.8 * (hi - lo) / 10000:
            fail(f"only {len(speeds)} ground-truth samples in the window")
        print(f"{check}: {len(speeds)} samples over {(hi - lo) / 1e6:.2f} s, max speed {max(speeds):.4f} m/s")
        if check == "stays_stopped" and max(speeds) > REST_M_S:
            fail("the robot moved")
        if check == "moving" and max(speeds) < 0.4:
            fail("the robot did not move again")
    elif check == "paused_after":
        # The controller's own report, through the bridge: its stamps are on
        # the bridge's wall clock, OFFSET_US off the real one (libfaketime).
        t_us, max_s, offset, lo = int(args[0]), float(args[1]), int(args[2]), int(args[3])
        paused = 2  # robot_state_t.MOTION_PAUSED
        later = [m for m in circles if m["_log_utime"] >= lo]
        worst = max((abs(m["utime"] - offset - m["_log_utime"]) for m in later), default=0)
        if worst > 50000:
            fail(f"ROBOT_CIRCLES stamps minus {offset} us are up to {worst / 1e6:.3f} s off the log's clock")
        seen = [(m["utime"] - offset, m["motion_state"]) for m in later]
        early = [t for t, s in seen if t < t_us and s == paused]
        if len([t for t, _ in seen if t < t_us]) < 10:
            fail(f"too few ROBOT_CIRCLES between {lo} and {t_us}")
        if early:
            fail(f"the controller reported PAUSED {(t_us - early[0]) / 1e6:.3f} s before {t_us}")
        first = next((t for t, s in seen if t >= t_us and s == paused), None)
        if first is None:
            fail(f"the controller never reported PAUSED after {t_us}")
        got = (first - t_us) / 1e6
        print(f"paused_after: PAUSED {got:.4f} s after {t_us} (want <= {max_s:.4f}), running before")
        if got > max_s:
            fail(f"PAUSED {got:.4f} s after, later than {max_s:.4f} s")
    elif check in ("health", "health_max"):
        name, bound = args[0], float(args[1])
        process = args[2] if len(args) > 2 else "robot_bridge"
        mine = [h for h in health if h["process"] == process]
        if not mine:
            fail(f"no HEALTH from {process}")
        last = mine[-1]
        values = dict(zip(last["metric_names"], last["metric_values"]))
        got = values.get(name)
        print(f"health: {process} {name} = {got} (level {last['level']}: {last['status_text']})")
        if got is None or (got < bound if check == "health" else got > bound):
            fail(f"{process} HEALTH {name} is {got}, want {'>=' if check == 'health' else '<='} {bound}")
    else:
        sys.exit(f"unknown check {check}")


if __name__ == "__main__":
    main()
