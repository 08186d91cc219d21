#!/usr/bin/env python3
"""A hostile CoLa-A scanner for the scanner_driver fault test.

Listens on PORT, waits for `sEN LMDscandata 1`, answers `sEA LMDscandata 1`,
then sends valid 1081-beam telegrams (every range of scan k is 1000 + k mm)
mixed with garbage, split telegrams and malformed ones, and closes. Writes a
JSON summary (valid seqs, malformed count) to SUMMARY.

Usage: fake_cola_server.py PORT SUMMARY
"""
import json
import sys
import time

from fake_device import accept_one

STX, ETX = b"\x02", b"\x03"
N = 1081


def hx(v):
    return format(v & 0xFFFFFFFF, "X")


def body(seq, n=N, count=None, values=None, rssi_count=None):
    dev_us = 1_000_000 + seq * 40_000
    toks = ["sSN", "LMDscandata", "1", "1", "FA4E", "0", "0", hx(seq), hx(seq), hx(dev_us), hx(dev_us + 1500),
            "0", "0", "0", "0", "0", "9C4", "168", "0", "2" if rssi_count is not None else "1",
            "DIST1", "3F800000", "00000000", hx(-450000), "9C4", hx(n if count is None else count)]
    toks += values if values is not None else [hx(1000 + seq)] * n
    if rssi_count is not None:
        toks += ["RSSI1", "3F800000", "00000000", hx(-450000), "9C4", hx(rssi_count)] + ["C8"] * rssi_count
    toks += ["0", "0", "0", "0", "0", "0"]
    return " ".join(toks).encode()


def framed(b):
    return STX + b + ETX


def main():
    port, summary = int(sys.argv[1]), sys.argv[2]
    conn = accept_one(port)
    req = b""
    while ETX not in req:
        chunk = conn.recv(100)
        if not chunk:
            sys.exit("client closed before its request")
        req += chunk
    if req.strip(STX + ETX) != b"sEN LMDscandata 1":
        sys.exit(f"unexpected request {req!r}")
    conn.sendall(framed(b"sEA LMDscandata 1"))

    valid, malformed = [], 0
    seq = 0

    def send_valid(data_filter=None):
        nonlocal seq
        valid.append(seq)
        t = framed(body(seq))
        seq += 1
        return t

    steps = []
    # 1. five plain valid scans, one per send
    for _ in range(5):
        steps.append(send_valid())
    # 2. garbage between telegrams (not a telegram: counted as garbage bytes only)
    steps.append(b"GARBAGE\r\n\xff\xfe")
    # 3. a truncated telegram: STX, half a scan, then a new STX with a valid scan
    steps.append(STX + body(999)[:3000])
    malformed += 1
    steps.append(send_valid())
    # 4. wrong value count (says 1280, carries 1081 + trailer)
    steps.append(framed(body(998, count=1280)))
    malformed += 1
    # 5. a non-hex token among the values
    vals = [hx(1000)] * N
    vals[500] = "ZZ"
    steps.append(framed(body(997, values=vals)))
    malformed += 1
    # 6. a huge count
    steps.append(framed(body(996, count=0xFFFFFFFF)))
    malformed += 1
    # 7. RSSI1 count differs from DIST1's
    steps.append(framed(body(995, rssi_count=1000)))
    malformed += 1
    # 8. an oversized telegram (> 256 KiB without ETX, then ETX)
    steps.append(STX + b"A " * 150_000 + ETX)
    malformed += 1
    # 9. a device error answer (not malformed, not a scan)
    steps.append(framed(b"sFA 5"))
    for s in steps:
        conn.sendall(s)
        time.sleep(0.02)
    # 10. valid scans split into 7-byte pieces, and a split across an STX boundary
    for _ in range(3):
        t = send_valid()
        for i in range(0, len(t), 7):
            conn.sendall(t[i:i + 7])
            time.sleep(0.0005)
    # 11. several valid scans in one send, with garbage between
    blob = send_valid() + b"\n\n" + send_valid() + send_valid()
    conn.sendall(blob)
    # 12. a final valid scan cut off by the close (never published)
    last = framed(body(seq))
    conn.sendall(last[: len(last) // 2])
    time.sleep(0.5)
    conn.close()
    with open(summary, "w") as f:
        json.dump({"valid": valid, "malformed": malformed}, f)
    print("done", flush=True)


if __name__ == "__main__":
    main()
