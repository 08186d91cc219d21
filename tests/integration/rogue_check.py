"""Checks a trial log against rogue inputs (tests/integration/test_rogue_inputs.sh).

Usage: rogue_check.py REPORT_JSON DUMP_JSONL ATTACK...
ATTACK = KIND:CHANNEL:NEEDLE, KIND one of
  forged    messages on CHANNEL that the real sender did not sign: sender "rogue",
            or a tag that is all zero (unsigned) or does not come from the cell
            (the forger's wrong key: told by the unsigned/"rogue" ones around it)
  replayed  messages on CHANNEL whose utime is older than the log's start (an old log)
  second    TRACKS messages whose sender_seq is below the one before (a second process
            with the same name: the two sequences interleave)
The attack window is [first, last] such message (event times). In it the
monitor's commands from 0.1 s on are STOP with NEEDLE in the reason, the robot
is at rest (ground truth TCP speed < 0.01 m/s) from 0.5 s on, and the consumer's
HEALTH counts rejections. The report must have no failure and no contact.
"""
import json
import sys

STOP = 2


def fail(what):
    print("FAIL " + what)
    sys.exit(1)


def ok(what):
    print("ok   " + what)


def check(cond, what):
    ok(what) if cond else fail(what)


report = json.load(open(sys.argv[1]))
events = [json.loads(line) for line in open(sys.argv[2])]
t_first = min(e["utime"] for e in events)
s = report["summary"]
check(s["failures"] == 0 and s.get("contacts", 0) == 0,
      f"no failed approach event, no contact ({s['failures']}, {s.get('contacts')}; {s['events']} events)")


def rel(t):
    return (t - t_first) * 1e-6


def window(kind, channel):
    times, last_seq = [], None
    for e in events:
        if e["channel"] != channel or "msg" not in e:
            continue
        m = e["msg"]
        if kind == "forged":
            bad = m.get("sender") == "rogue" or not any(m.get("auth_tag", [0]))
        elif kind == "replayed":
            bad = m["utime"] < t_first - 1_000_000
        else:  # second (a replayed old log is not a second tracker)
            if m["utime"] < t_first - 1_000_000:
                continue
            seq = m.get("sender_seq", 0)
            bad = last_seq is not None and seq < last_seq  # the two sequences interleave
            last_seq = seq
        if bad:
            times.append(e["utime"])
    return (min(times), max(times)) if times else None


def consumer(channel):
    if channel == "SSM_COMMAND":
        return "robot_bridge"
    return "tracker" if channel.startswith("SCAN_") else "ssm_monitor"


for attack in sys.argv[3:]:
    kind, channel, needle = attack.split(":", 2)
    w = window(kind, channel)
    check(w is not None, f"{kind} messages on {channel} in the log")
    a, b = w
    print(f"     {kind} {channel}: {rel(a):.2f}..{rel(b):.2f} s")
    # The live monitor's commands (a replayed log's old commands carry old utimes).
    cmds = [e for e in events if e["channel"] == "SSM_COMMAND" and e["msg"].get("sender") == "ssm_monitor"
            and any(e["msg"]["auth_tag"]) and abs(e["msg"]["utime"] - e["utime"]) < 1_000_000
            and a + 100_000 <= e["utime"] <= b]
    check(len(cmds) > 10, f"{len(cmds)} monitor commands during the attack on {channel}")
    bad = [e for e in cmds if e["msg"]["op"] != STOP or needle not in e["msg"]["reason"]]
    check(not bad, f"every one STOP naming '{needle}'" +
          (f" (first exception at {rel(bad[0]['utime']):.2f} s: op {bad[0]['msg']['op']}, "
           f"{bad[0]['msg']['reason']})" if bad else f" ({cmds[0]['msg']['reason'][:110]})"))
    gt = [e for e in events if e["channel"] == "GROUND_TRUTH" and a + 500_000 <= e["utime"] <= b]
    moving = [e for e in gt if e["msg"]["tcp_speed_m_s"] > 0.01]
    check(gt and not moving, f"robot at rest from 0.5 s into the attack ({len(gt)} samples" +
          (f"; moving at {rel(moving[0]['utime']):.2f} s, {moving[0]['msg']['tcp_speed_m_s']:.3f} m/s)" if moving else ")"))
    if kind == "forged" and channel in ("TRACKS", "OCCLUSION", "ROBOT_CIRCLES"):
        st = [e for e in events if e["channel"] == "SSM_STATUS" and a + 100_000 <= e["utime"] <= b]
        check(st and all(channel in e["msg"]["rogue_inputs"] for e in st),
              f"SSM_STATUS names {channel} under attack ({len(st)} statuses)")
    who = consumer(channel)
    counts = {}
    for e in events:
        if e["channel"] != "HEALTH" or e["msg"]["process"] != who or e["utime"] < a:
            continue
        for n, v in zip(e["msg"]["metric_names"], e["msg"]["metric_values"]):
            if "rejected_" in n and not n.endswith("_rate_hz"):
                counts[n] = max(counts.get(n, 0), v)
    if channel.startswith("SCAN_"):
        counts = {n: v for n, v in counts.items() if channel.split("_", 1)[1] in n}
    elif channel == "TRACKS":
        counts = {n: v for n, v in counts.items() if n.startswith("tracks_")}
    elif channel == "ROBOT_CIRCLES":
        counts = {n: v for n, v in counts.items() if n.startswith("robot_")}
    elif channel == "SSM_COMMAND":  # the bridge's command input counts without a prefix
        counts = {n: v for n, v in counts.items() if n.startswith("rejected_")}
    want = {"forged": ["unsigned", "bad_tag", "unknown_sender"], "replayed": [], "second": ["replayed"]}[kind]
    for reason in want:
        check(any(n.endswith("rejected_" + reason) and v > 0 for n, v in counts.items()),
              f"{who} HEALTH counts {reason} on {channel}")
    check(sum(counts.values()) > 0, f"{who} HEALTH counted {int(sum(counts.values()))} rejections on {channel}: "
          + ", ".join(f"{n} {int(v)}" for n, v in sorted(counts.items()) if v > 0))
print("rogue checks passed")
