"""What the fake scanners of the integration tests share: one TCP client on
127.0.0.1:PORT, accepted within 10 s, with Nagle off (a telegram leaves whole
and at once). Prints "listening" when the port is open (the test waits for it);
the port closes once the client is in (one connection per run)."""
import socket


def accept_one(port, timeout_s=10):
    srv = socket.socket()
    srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    srv.bind(("127.0.0.1", port))
    srv.listen(1)
    print("listening", flush=True)
    srv.settimeout(timeout_s)
    conn, _ = srv.accept()
    srv.close()
    conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return conn
