#!/usr/bin/env python3
"""The Betaflight SITL that scripts/betaflight/build.sh built, started and spoken to as quadsim
will speak to it (issue 33), with the standard library only:

    python3 scripts/betaflight/test_sitl.py PATH_TO_betaflight_SITL

1. Started in a fresh working folder (it writes eeprom.bin there), it listens on TCP 5761
   (its CLI and MSP) within 10 s.
2. One state packet, one motor packet, the exchange quadsim will clock: the SITL sends at most
   one motor packet (UDP 9002, 4 floats) per state packet: with none sent, no motor packet in
   1 s (after the one it sends as it starts); then 200 state packets on UDP 9003 (the 18 doubles of its fdm_packet: time, gyro,
   specific force, attitude quaternion w x y z, velocity, position, pressure; at rest and
   level, 1 ms apart in simulated time), each sent when the last was answered (or after 0.5 s
   unanswered), after a 0.5 s warm-up, get at least 195 motor packets and no more than 200,
   all motors at 0 (disarmed). (That holds
   with or without SIMULATOR_GYROPID_SYNC, which build.sh turns on and checks it could: that
   the PID loop itself runs once per state packet shows once the bridge arms and flies it.)
3. Its CLI: '#' opens it and 'version' names Betaflight 4.6.0 SITL, within 5 s (state packets
   keep coming meanwhile, as the simulator will send them).
4. It is stopped (only the process this script started) and its folder removed.

Exits non-zero with the step that failed.
"""

import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

CLI_PORT = 5761
STATE_PORT = 9003
MOTOR_PORT = 9002


def state_packet(t_s):
    """The SITL's fdm_packet at rest and level: specific force +g along body z up."""
    return struct.pack("<18d", t_s, 0, 0, 0, 0, 0, 9.80665, 1, 0, 0, 0,
                       0, 0, 0, 0, 0, 0, 101325.0)


def fail(message):
    print(f"test_sitl.py: {message}", file=sys.stderr)
    sys.exit(1)


def read_for(sock, seconds):
    """Everything the socket sends within `seconds`."""
    data = b""
    end = time.monotonic() + seconds
    sock.settimeout(0.1)
    while time.monotonic() < end:
        try:
            chunk = sock.recv(4096)
        except socket.timeout:
            continue
        if not chunk:
            break
        data += chunk
    return data


def read_for_udp(sock, seconds):
    """How many datagrams the socket receives within `seconds`."""
    count = 0
    end = time.monotonic() + seconds
    sock.settimeout(0.05)
    while time.monotonic() < end:
        try:
            sock.recv(64)
            count += 1
        except socket.timeout:
            pass
    return count


def main():
    if len(sys.argv) != 2 or not os.access(sys.argv[1], os.X_OK):
        fail("usage: test_sitl.py PATH_TO_betaflight_SITL (an executable; scripts/betaflight/build.sh prints it)")
    binary = os.path.abspath(sys.argv[1])
    for port, kind in [(CLI_PORT, socket.SOCK_STREAM), (STATE_PORT, socket.SOCK_DGRAM),
                       (MOTOR_PORT, socket.SOCK_DGRAM)]:
        probe = socket.socket(socket.AF_INET, kind)
        # A closed connection's TIME_WAIT does not hold the port against a listener.
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(("127.0.0.1", port))
        except OSError:
            fail(f"port {port} is taken (another SITL running?): stop it first")
        finally:
            probe.close()
    motors = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    motors.bind(("127.0.0.1", MOTOR_PORT))
    state = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    work = tempfile.mkdtemp(prefix="quadsim-sitl-")
    log = open(os.path.join(work, "sitl.log"), "wb")
    proc = subprocess.Popen([binary], cwd=work, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    stop = threading.Event()
    feeder = None
    try:
        cli = None
        deadline = time.monotonic() + 10.0
        while cli is None:
            if proc.poll() is not None:
                fail(f"the SITL exited with {proc.returncode} before listening on {CLI_PORT}")
            try:
                cli = socket.create_connection(("127.0.0.1", CLI_PORT), timeout=1.0)
            except OSError:
                if time.monotonic() > deadline:
                    fail(f"the SITL did not listen on TCP {CLI_PORT} within 10 s")
                time.sleep(0.1)
        print(f"1. listening on TCP {CLI_PORT}")
        # It sends one motor packet as it starts (measured: one, 0.5 s in); after that none
        # without a state packet.
        motors.settimeout(0.1)
        started = []
        end = time.monotonic() + 1.5
        while time.monotonic() < end:
            try:
                started.append(motors.recv(64))
            except socket.timeout:
                pass
        if len(started) > 1:
            fail(f"{len(started)} motor packets as it started, with no state packet sent")
        motors.settimeout(1.0)
        try:
            stray = motors.recv(64)
            fail(f"a motor packet came with no state packet sent ({stray!r})")
        except socket.timeout:
            pass
        # Warm-up: its first state packet only restarts its clock (a gap of more than 0.5 s
        # does), and its rate estimate needs a few; 0.5 s of packets 1 ms apart, each answered
        # at most once.
        t = 0.0
        sent, warm = 0, 0
        motors.setblocking(False)
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            state.sendto(state_packet(t), ("127.0.0.1", STATE_PORT))
            t += 0.001
            sent += 1
            time.sleep(0.001)
            while True:
                try:
                    motors.recv(64)
                    warm += 1
                except BlockingIOError:
                    break
        if warm > sent or warm == 0:
            fail(f"{warm} motor packets for {sent} state packets in the warm-up")
        # Straight on, without a pause: the SITL's clock runs at the rate it estimates from the
        # last two packets (simulated over real time), so a pause would slow it to a crawl.
        # Each packet is sent when the last was answered, or after 0.5 s without an answer (a
        # loaded machine loses one now and then: measured, 1 run in 5 under two busy cores
        # lost the first); at most 5 of 200 may go unanswered, and no packet is answered twice.
        replies, missed = 0, 0
        motors.settimeout(0.5)
        for k in range(200):
            state.sendto(state_packet(t), ("127.0.0.1", STATE_PORT))
            t += 0.001
            try:
                packet = motors.recv(64)
            except socket.timeout:
                missed += 1
                continue
            if len(packet) != 16:
                fail(f"a motor packet of {len(packet)} bytes, not 4 floats")
            speeds = struct.unpack("<4f", packet)
            if any(v != 0.0 for v in speeds):
                fail(f"disarmed, yet motor outputs {speeds}")
            replies += 1
        late = read_for_udp(motors, 0.5)
        if missed > 5:
            fail(f"{missed} of 200 state packets got no motor packet within 0.5 s")
        if replies + late > 200:
            fail(f"{replies + late} motor packets for 200 state packets")
        print(f"2. one for one: none without state packets; {warm} for {sent} in the warm-up, then {replies} for 200 ({missed} unanswered, {late} late)")

        def feed():
            t = 1.0
            while not stop.is_set():
                state.sendto(state_packet(t), ("127.0.0.1", STATE_PORT))
                t += 0.001
                time.sleep(0.0005)

        feeder = threading.Thread(target=feed, daemon=True)
        feeder.start()
        cli.sendall(b"#")
        opened = read_for(cli, 5.0)
        if b"Entering CLI Mode" not in opened:
            fail(f"fed state packets, the CLI did not open within 5 s (got {opened[:120]!r})")
        cli.sendall(b"version\n")
        version = read_for(cli, 3.0)
        if b"Betaflight / SITL" not in version or b"4.6.0" not in version:
            fail(f"'version' did not name Betaflight 4.6.0 SITL (got {version[:200]!r})")
        line = next(l for l in version.decode(errors="replace").splitlines() if "Betaflight" in l)
        print(f"3. the CLI answers: {line.strip(' #')}")
        cli.close()
    finally:
        stop.set()
        if feeder is not None:
            feeder.join(timeout=2.0)
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(timeout=5.0)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        log.close()
        motors.close()
        state.close()
        shutil.rmtree(work, ignore_errors=True)
    print("4. stopped, its folder removed")


if __name__ == "__main__":
    main()
