#!/usr/bin/env python3
"""A hostile CoLa-B (binary) scanner for test_scanner_cola_b.sh.

Listens on PORT, waits for the binary `sEN LMDscandata 1`, answers
`sEA LMDscandata 1`, then sends valid 811-beam scans (every range of scan k
is 1000 + k mm) mixed with garbage, bad checksums, wrong lengths, a lying
beam count and split frames, and closes. Writes a JSON summary (valid seqs,
malformed count, beams) to SUMMARY.

Usage: fake_cola_b_server.py PORT SUMMARY
"""
import json
import struct
import sys
import time

from fake_device import accept_one

MARKER = b"\x02\x02\x02\x02"
N = 811
STEP = 3333  # 1/10000 deg


def xor(b):
    x = 0
    for c in b:
        x ^= c
    return x


def frame(payload, length=None, checksum=None):
    length = len(payload) if length is None else length
    checksum = xor(payload) if checksum is None else checksum
    return MARKER + struct.pack(">I", length) + payload + bytes([checksum])


def scan_payload(seq, values=None, count=None):
    dev_us = 1_000_000 + seq * 66_667
    values = [1000 + seq] * N if values is None else values
    p = b"sSN LMDscandata "
    p += struct.pack(">HHIBBHHIIBBBBHII", 1, 1, 0x1234567, 0, 0, seq, seq, dev_us, dev_us + 1500,
                     0, 0, 0, 0, 0, 1500, 0x36)
    p += struct.pack(">H", 0)  # encoders
    p += struct.pack(">H", 1)  # one 16-bit channel
    p += b"DIST1" + struct.pack(">ffiHH", 1.0, 0.0, -450000, STEP, len(values) if count is None else count)
    p += b"".join(struct.pack(">H", v) for v in values)
    p += struct.pack(">HHHHHH", 0, 0, 0, 0, 0, 0)  # 8-bit channels, position, name, comment, time, event
    return p


def main():
    port, summary = int(sys.argv[1]), sys.argv[2]
    conn = accept_one(port)
    want = frame(b"sEN LMDscandata \x01")
    req = b""
    while len(req) < len(want):
        chunk = conn.recv(100)
        if not chunk:
            sys.exit("client closed before its request")
        req += chunk
    if req != want:
        sys.exit(f"unexpected request {req!r}")
    conn.sendall(frame(b"sEA LMDscandata \x01"))

    valid, malformed, seq = [], 0, 0

    def good():
        nonlocal seq
        valid.append(seq)
        seq += 1
        return frame(scan_payload(seq - 1))

    def bad(p):
        nonlocal malformed, seq
        malformed += 1
        seq += 1  # a lost scan: the driver must not publish it
        return p

    steps = [good() for _ in range(5)]
    # Garbage between frames (no 0x02 in it): counted as garbage bytes only.
    steps.append(b"GARBAGE\r\n\xff\xfe")
    steps.append(good())
    # A flipped checksum.
    p = scan_payload(seq)
    steps.append(bad(frame(p, checksum=xor(p) ^ 0x5A)))
    steps.append(good())
    # Length 10 bytes short: the checksum is read from inside the payload.
    p = scan_payload(seq)
    assert p[len(p) - 10] != xor(p[:-10])
    steps.append(bad(frame(p, length=len(p) - 10)))
    steps.append(good())
    # Length 50 bytes long: the next (valid) frame arrives inside it; the
    # checksum is then read from inside that frame and fails.
    p = scan_payload(seq)
    steps.append(bad(frame(p, length=len(p) + 50)))
    nxt = good()
    assert nxt[49] != xor(p + nxt[:49])
    steps.append(nxt)
    # A length below any command, and a hostile 1 GiB length.
    steps.append(bad(MARKER + struct.pack(">I", 1) + b"s"))
    steps.append(good())
    steps.append(bad(MARKER + struct.pack(">I", 1 << 30) + b"sSN LMDscandata " + b"\x00" * 64))
    steps.append(good())
    # A lying beam count: says 811, carries 700 values (framed correctly).
    steps.append(bad(frame(scan_payload(seq, values=[1000 + seq] * 700, count=N))))
    steps.append(good())
    # A device refusal: an answer, not malformed.
    steps.append(frame(b"sFA\x00\x03"))
    # One frame byte by byte, then two in one send.
    one = good()
    steps += [one[i:i + 1] for i in range(len(one))]
    steps.append(good() + good())
    steps.append(good())
    for s in steps:
        conn.sendall(s)
        time.sleep(0.001 if len(s) == 1 else 0.02)
    time.sleep(0.3)
    conn.close()
    json.dump({"valid": valid, "malformed": malformed, "beams": N}, open(summary, "w"))


main()
