# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A lower minimum TCP retransmission time-out on this process's own TCP connections.

Between hosts our Fast DDS profile carries the data over TCP (fastdds_profile_large_data.xml).
A small message (a goal, its acceptance) whose one packet is lost is sent again only after
Linux's minimum retransmission time-out, 200 ms, where a turn takes ~20 ms: on a link losing 5 %
of its packets that was most of what the loss cost. Linux 6.15 and later take the minimum per
socket (TCP_RTO_MIN_US), without root; Fast DDS does not set it, so the node sets it on the TCP
sockets its process holds, found in /proc/self/fd (a connection accepted later inherits it from
its listening socket; one opened later is found at the next look). The host-wide alternative is
`sysctl net.ipv4.tcp_rto_min_us`, a root setting.

CURIOSITY_TCP_RTO_MIN_MS: the minimum in ms (5-200; the kernel rounds it up to its clock's
ticks), 0 to keep the kernel's; unset: DEFAULT_MS with our LARGE_DATA profile, the kernel's with
any other (one host has no TCP connection).
"""

import errno
import os
import socket

from curiosity_common.discovery import wide_profile_in_use

VARIABLE = 'CURIOSITY_TCP_RTO_MIN_MS'
DEFAULT_MS = 10.0          # bench/two_hosts.py: 5 % loss then cost 1.19x the clean link, not 1.9x
RANGE_MS = (5.0, 200.0)    # below ~2 clock ticks Linux refuses it; 200 ms is its own minimum
# Linux's uapi number (include/uapi/linux/tcp.h); Python 3.11's socket module does not name it.
TCP_RTO_MIN_US = getattr(socket, 'TCP_RTO_MIN_US', 45)


def rto_min_ms(environ=None):
    """Return the minimum (ms) this process should set, or None; ValueError names a bad value."""
    env = os.environ if environ is None else environ
    text = env.get(VARIABLE, '').strip()
    if not text:
        return DEFAULT_MS if wide_profile_in_use(env) else None
    try:
        value = float(text)
    except ValueError:
        value = float('nan')
    if value == 0.0:
        return None
    if not RANGE_MS[0] <= value <= RANGE_MS[1]:
        raise ValueError(f"environment variable {VARIABLE} is '{text}'; expected a time in ms "
                         f"from {RANGE_MS[0]:g} to {RANGE_MS[1]:g}, or 0 for the kernel's")
    return value


class Unsupported(OSError):
    """This kernel cannot set the minimum per socket (Linux before 6.15)."""


class RtoTuner:
    """Sets TCP_RTO_MIN_US on every TCP socket of this process that it has not set yet."""

    def __init__(self, milliseconds, fd_dir='/proc/self/fd'):
        """Check on a socket of its own that the kernel takes it: Unsupported, ValueError."""
        self.microseconds = int(milliseconds * 1000)
        self.fd_dir = fd_dir
        self._done = set()        # 'socket:[inode]' of the sockets looked at so far
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
            try:
                probe.setsockopt(socket.IPPROTO_TCP, TCP_RTO_MIN_US, self.microseconds)
            except OSError as error:
                if error.errno == errno.ENOPROTOOPT:
                    raise Unsupported(error.errno, 'this kernel has no per-socket minimum '
                                      'TCP retransmission time-out (Linux 6.15 and later)')
                raise ValueError(f'the kernel refuses a minimum TCP retransmission time-out '
                                 f'of {milliseconds:g} ms ({VARIABLE}): {error.strerror}')
            # What the kernel made of it: rounded up to its clock's ticks.
            self.milliseconds = probe.getsockopt(socket.IPPROTO_TCP, TCP_RTO_MIN_US) / 1000

    def tune(self):
        """Set it on the TCP sockets not looked at yet; return how many got it."""
        tuned, seen = 0, set()
        for name in os.listdir(self.fd_dir):
            try:
                target = os.readlink(os.path.join(self.fd_dir, name))
            except OSError:           # closed meanwhile (listdir's own descriptor among them)
                continue
            if not target.startswith('socket:'):
                continue
            seen.add(target)
            if target not in self._done:
                tuned += self._tune_one(int(name))
                self._done.add(target)
        self._done &= seen            # an inode number is reused once its socket is closed
        return tuned

    def _tune_one(self, fd):
        try:
            copy = os.dup(fd)         # closing a duplicate leaves the process's own open
        except OSError:               # closed meanwhile
            return 0
        try:
            sock = socket.socket(fileno=copy)
        except OSError:               # its number reused by something else meanwhile
            os.close(copy)
            return 0
        with sock:
            if sock.family not in (socket.AF_INET, socket.AF_INET6) \
                    or sock.type != socket.SOCK_STREAM:
                return 0
            try:
                sock.setsockopt(socket.IPPROTO_TCP, TCP_RTO_MIN_US, self.microseconds)
            except OSError:
                return 0
            return 1
