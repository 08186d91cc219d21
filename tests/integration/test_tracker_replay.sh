#!/usr/bin/env bash
# The live tracker over real LCM multicast (inside ctest's private network namespace):
#   scenario_log renders nist_dynamic_1.0 (2 s of empty cell first) into a log
#   (unsigned scans, sender scanner_<id>, stamps of the render)
#   -> ssm_replay --resign (fresh tags, seqs and stamps, as live drivers would
#      send them) plays its first 1.5 s -> tracker --record-background records 20 frames, exits 0
#   -> tracker (legs) and tracker --impl pcl --tracks-channel TRACKS_PCL run side by side
#      while ssm_replay --resign plays 2..16 s at 1x and ssm_logger records (at 1x: re-signed
#      stamps follow the replay's pace, and a faster replay would make the humans faster)
#   -> the recorded scans as they are (not re-signed): rejected, both trackers FAULT "rogue"
#   -> track_compare (truth stamps moved onto the replay's time, as the
#      re-signed scans' were): MOTA >= 0.9 and MOTP <= 0.10 m for both; every
#      list signed by `tracker`; FAULT lists once the scans stop.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_tracker_replay
FAIL_TAIL=5
cfg="$SRC/config/tracker/nist.yaml"
key="$SRC/config/keys/demo_cell.key"

echo "== 1. render the scenario"
"$BIN/scenario_log" "$SRC/config/scenarios/nist_dynamic_1.0.yaml" --empty-s 2 -o "$work/in.lcm"

echo "== 2. record a background from the empty cell"
start_bg rec "$BIN/tracker" --config "$cfg" --record-background "$work/bg.yaml" --frames 20
sleep 0.5
"$BIN/ssm_replay" "$work/in.lcm" --end 1.5 --channels 'SCAN_.*' --resign "$key" 2>"$work/replay1.err"
wait_ok rec "tracker --record-background"
grep -q "background of 20 frames" "$work/rec.err" || fail "no background written"

echo "== 3. two trackers side by side on the replayed scans"
start_bg logger "$BIN/ssm_logger" -o "$work/out.lcm" --channels 'TRACKS.*|GROUND_TRUTH'
wait_for "$work/logger.err" "recording to"
start_bg legs "$BIN/tracker" --config "$cfg" --background "$work/bg.yaml"
start_bg pcl "$BIN/tracker" --config "$cfg" --background "$work/bg.yaml" --impl pcl --tracks-channel TRACKS_PCL \
  --occlusion-channel OCCLUSION_PCL
wait_for "$work/legs.err" "publishing TRACKS"
wait_for "$work/pcl.err" "publishing TRACKS_PCL"
"$BIN/ssm_replay" "$work/in.lcm" --start 2 --end 16 --channels 'SCAN_.*|GROUND_TRUTH' \
  --resign "$key" 2>"$work/replay2.err"
sleep 0.6   # scans have stopped: the trackers report FAULT
# The recorded scans unchanged: unsigned (and old), so both trackers reject
# them and publish FAULT lists naming the rogue channel.
"$BIN/ssm_replay" "$work/in.lcm" --start 15 --end 15.3 --channels 'SCAN_.*' 2>"$work/replay3.err"
sleep 0.3
stop_bg legs pcl   # the two trackers
sleep 0.2
kill -INT "$logger_pid"
wait "$logger_pid" || true

grep -q "rogue" "$work/legs.err" || fail "legs tracker: no rogue-input log line"
grep -q "rogue" "$work/pcl.err" || fail "pcl tracker: no rogue-input log line"

echo "== 4. compare"
# The re-signed scans' stamps follow the replay's time map; ground truth is not
# a signed type and keeps the render's stamps. Move each truth stamp onto the
# replay's time (the logger's receive time, which is what the map gave it,
# within the LCM transit) so that track_compare pairs lists and truth.
python3 - "$work/out.lcm" "$work/cmp_in.lcm" <<'PY'
import struct, sys
src, dst = sys.argv[1], sys.argv[2]
data = open(src, "rb").read()
out, i, n = bytearray(), 0, 0
while i + 28 <= len(data):
    sync, num, ts, clen, dlen = struct.unpack_from(">IqqII", data, i)
    assert sync == 0xEDA1DA01, ("bad sync at", i)
    ch = data[i + 28:i + 28 + clen]
    payload = bytearray(data[i + 28 + clen:i + 28 + clen + dlen])
    if ch == b"GROUND_TRUTH":
        struct.pack_into(">q", payload, 8, ts)   # utime: the first field after the 8-byte fingerprint
        n += 1
    out += struct.pack(">IqqII", sync, num, ts, clen, dlen) + ch + payload
    i += 28 + clen + dlen
open(dst, "wb").write(out)
print("truth samples moved onto the replay time:", n)
PY
"$BIN/ssm_logtool" dump "$work/out.lcm" | python3 -c '
import json, sys
rogue, lists = {}, {}
for line in sys.stdin:
    ev = json.loads(line)
    ch = ev["channel"]
    if not ch.startswith("TRACKS"):
        continue
    m = ev["msg"]
    lists[ch] = lists.get(ch, 0) + 1
    assert m["sender"] == "tracker", (ch, m["sender"])
    assert any(m["auth_tag"]), (ch, "unsigned list")
    if m["status"] == 2 and "rogue input on SCAN_" in m["status_text"]:
        rogue[ch] = rogue.get(ch, 0) + 1
        assert m["ntracks"] == 0, (ch, "tracks in a FAULT list")
assert set(lists) == {"TRACKS", "TRACKS_PCL"}, lists
assert set(rogue) == {"TRACKS", "TRACKS_PCL"}, ("no rogue FAULT lists", rogue)
print("signed lists:", lists, "rogue FAULT lists:", rogue)
' || fail "track lists not signed, or no FAULT for the rogue scans"
"$BIN/track_compare" "$work/cmp_in.lcm" --truth GROUND_TRUTH --tracks TRACKS,TRACKS_PCL --json "$work/cmp.json" \
  | tee "$work/cmp.txt"
python3 - "$work/cmp.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for ch, name in (("TRACKS", "legs"), ("TRACKS_PCL", "pcl")):
    c = r["channels"][ch]
    assert c["tracker_name"] == name, (ch, c["tracker_name"])
    assert c["frames"] > 300, (ch, "frames", c["frames"])
    assert c["mota"] >= 0.9, (ch, "MOTA", c["mota"])
    assert c["motp_m"] <= 0.10, (ch, "MOTP", c["motp_m"])
    assert c["faults"] > 0, (ch, "no FAULT list after the scans stopped")
print("ok")
PY
