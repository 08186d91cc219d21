#!/usr/bin/env python3
"""A hostile SCIP 2.0 scanner (a UST-10LX) for test_scanner_scip2.sh.

Listens on --port, answers QT, VV and PP like a UST-10LX, acknowledges the
driver's MD request, then sends valid 1081-step scan blocks (every range of
valid scan k is 1000 + k mm) mixed with garbage, a block split into small
pieces, a bad checksum, a line of the wrong length, a lying count and a
device error; prints "expect VALID MALFORMED GARBAGE_BYTES DEVICE_ERRORS"
and "done", then idles until
the driver closes. The encodings are written out here independently of the
C++ codec.
"""
import argparse
import time

from fake_device import accept_one

N = 1081


def sum_char(b):
    return bytes([(sum(b) & 0x3F) + 0x30])


def line(b):
    return b + sum_char(b) + b"\n"


def enc(v, width):
    return bytes(0x30 + ((v >> (6 * i)) & 0x3F) for i in range(width - 1, -1, -1))


def param(key, value):
    kv = f"{key}:{value}".encode()
    return kv + b";" + sum_char(kv) + b"\n"


def reply(echo, status, body=b""):
    return echo + b"\n" + line(status) + body + b"\n"


PP = [("MODL", "UST-10LX"), ("DMIN", "20"), ("DMAX", "30000"), ("ARES", "1440"), ("AMIN", "0"), ("AMAX", "1080"),
      ("AFRT", "540"), ("SCAN", "2400")]
VV = [("VEND", "Hokuyo Automatic Co., Ltd."), ("PROD", "fake"), ("FIRM", "0"), ("PROT", "SCIP 2.0"), ("SERI", "H0")]


def scan_lines(mm, stamp_ms, values=N):
    data = b"".join(enc(mm, 3) for _ in range(values))
    return [b"MD0000108001000\n", line(b"99"), line(enc(stamp_ms & 0xFFFFFF, 4))] + \
        [line(data[i:i + 64]) for i in range(0, len(data), 64)] + [b"\n"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", type=int, required=True)
    args = ap.parse_args()
    conn = accept_one(args.port)
    buf = b""
    while b"MD" not in buf or not buf.endswith(b"\n"):
        chunk = conn.recv(100)
        if not chunk:
            raise SystemExit("client closed during the handshake")
        buf += chunk
        while b"\n" in buf and not buf.startswith(b"MD"):
            cmd, buf = buf.split(b"\n", 1)
            if cmd == b"QT":
                conn.sendall(reply(b"QT", b"00"))
            elif cmd == b"VV":
                conn.sendall(reply(b"VV", b"00", b"".join(param(k, v) for k, v in VV)))
            elif cmd == b"PP":
                conn.sendall(reply(b"PP", b"00", b"".join(param(k, v) for k, v in PP)))
            else:
                raise SystemExit(f"unexpected command {cmd!r}")
    md = buf.split(b"\n", 1)[0]
    if md != b"MD0000108001000":
        raise SystemExit(f"unexpected scan request {md!r}")
    conn.sendall(reply(md, b"00"))

    valid, malformed, stamp = 0, 0, 1000

    def send(parts, pause=0.025):
        nonlocal stamp
        conn.sendall(b"".join(parts))
        stamp += 25
        time.sleep(pause)

    def good():
        nonlocal valid
        parts = scan_lines(1000 + valid, stamp)
        valid += 1
        return parts

    send(good())
    send([b"\x00\xff\x13garbage"] + good())          # junk glued to an echo
    send([b"noise line\n", b"\n"] + good())          # a junk line and a stray LF
    lines = good()                                   # split into 7-byte pieces
    valid_split = b"".join(lines)
    for i in range(0, len(valid_split), 7):
        conn.sendall(valid_split[i:i + 7])
        time.sleep(0.0005)
    stamp += 25
    # A bad checksum: one data character changed.
    bad = scan_lines(2000, stamp)
    bad[5] = bad[5][:10] + (b"1" if bad[5][10:11] == b"0" else b"0") + bad[5][11:]
    send(bad)
    malformed += 1
    send(good())
    # A data line of the wrong length (63 characters with a right checksum).
    wl = scan_lines(2000, stamp)
    wl[4] = line(wl[4][:63])
    send(wl)
    malformed += 1
    # A lying count: a value missing (the last line 3 characters short, its checksum right).
    lie = scan_lines(2000, stamp)
    lie[-2] = line(lie[-2][:-5])
    send(lie)
    malformed += 1
    send(good())
    # A device error: counted apart, not malformed.
    send([reply(md, b"0E")])
    # Two blocks in one write, the second with a wrong status checksum.
    bs = scan_lines(2000, stamp)
    bs[1] = b"99c\n"
    send(good() + bs)
    malformed += 1
    send(good())
    garbage = len(b"\x00\xff\x13garbage") + len(b"noise line\n") + 1
    print(f"expect {valid} {malformed} {garbage} 1", flush=True)  # the last: device errors
    print("done", flush=True)
    conn.settimeout(30)
    try:
        while conn.recv(100):
            pass
    except OSError:
        pass


if __name__ == "__main__":
    main()
