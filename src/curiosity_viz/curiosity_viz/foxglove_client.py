# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A small Foxglove WebSocket client on the standard library alone, and `foxglove_probe`.

The venv has no WebSocket client library; this speaks just enough of RFC 6455 (the handshake,
masked client frames, fragments, ping, close) and of Foxglove's protocol (serverInfo, advertise,
unadvertise, subscribe, message data) to check what a server serves, without a browser:

    ros2 run curiosity_viz foxglove_probe --port 8765 [--topic /curiosity/annotated_image ...]

connects, waits until each topic is advertised, subscribes and prints the first message's size;
exit code 0 when every topic sent one, 1 when one did not within --timeout seconds.
"""

import argparse
import base64
from collections import defaultdict, deque
import hashlib
import json
import os
import re
import socket
import struct
import sys
import time

SUBPROTOCOL = 'foxglove.sdk.v1'
_GUID = '258EAFA5-E914-47DA-95CA-C5AB0DC85B11'     # RFC 6455's handshake constant
OP_CONTINUATION, OP_TEXT, OP_BINARY, OP_CLOSE, OP_PING, OP_PONG = 0, 1, 2, 8, 9, 10
MESSAGE_DATA = 0x01                                 # Foxglove's binary opcode for a message
_HEADER = struct.Struct('<BIQ')                      # opcode, subscription id, log time (ns)
MAX_RESUBSCRIBE = 20


class ProtocolError(RuntimeError):
    """The server answered outside the WebSocket or Foxglove protocol, or closed."""


def _parse_frame(data):
    """Return (fin, opcode, payload, bytes used) of the frame data starts with, or None."""
    if len(data) < 2:
        return None
    first, second = data[0], data[1]
    length, at = second & 0x7F, 2
    if length == 126:
        if len(data) < 4:
            return None
        length, at = struct.unpack_from('>H', data, 2)[0], 4
    elif length == 127:
        if len(data) < 10:
            return None
        length, at = struct.unpack_from('>Q', data, 2)[0], 10
    mask = None
    if second & 0x80:
        if len(data) < at + 4:
            return None
        mask, at = data[at:at + 4], at + 4
    if len(data) < at + length:
        return None
    payload = data[at:at + length]
    if mask:
        payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
    return bool(first & 0x80), first & 0x0F, payload, at + length


class FoxgloveClient:
    """One connection to a Foxglove WebSocket server."""

    def __init__(self, host='127.0.0.1', port=8765, timeout=10.0):
        """Connect and wait for serverInfo; ProtocolError, TimeoutError or OSError if none."""
        self.channels = {}                      # channel id -> the advertised channel (dict)
        self.server_info = None
        self.statuses = []                      # the server's status messages (errors...)
        self._subscriptions = {}                # subscription id -> channel id
        self._retries = defaultdict(int)        # subscription id -> subscribes sent again
        self._messages = defaultdict(deque)     # subscription id -> [(log time, payload)]
        self._buffer = b''
        self._opcode, self._parts = None, []    # a fragmented message being received
        self._sock = socket.create_connection((host, port), timeout=timeout)
        try:
            self._handshake(host, port)
            # A server's first message names it (Foxglove's protocol): connected means that.
            self._until(lambda: self.server_info, timeout, 'no serverInfo from the server')
        except BaseException:
            self._sock.close()
            raise

    def __enter__(self):
        """Return the client."""
        return self

    def __exit__(self, *_):
        """Close the connection."""
        self.close()

    def close(self):
        """Send a close frame (best effort) and close the socket."""
        try:
            self._send(OP_CLOSE, struct.pack('>H', 1000))
        except OSError:
            pass
        self._sock.close()

    # -- RFC 6455 ---------------------------------------------------------------------------

    def _handshake(self, host, port):
        key = base64.b64encode(os.urandom(16)).decode()
        self._sock.sendall(
            (f'GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n'
             f'Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n'
             f'Sec-WebSocket-Protocol: {SUBPROTOCOL}\r\n\r\n').encode())
        while b'\r\n\r\n' not in self._buffer:
            self._fill()
        head, self._buffer = self._buffer.split(b'\r\n\r\n', 1)
        lines = head.decode('latin-1').split('\r\n')
        if not lines[0].startswith('HTTP/1.1 101'):
            raise ProtocolError(f'handshake refused: {lines[0]!r}')
        headers = {k.strip().lower(): v.strip() for k, _, v in
                   (line.partition(':') for line in lines[1:])}
        accept = base64.b64encode(hashlib.sha1((key + _GUID).encode()).digest()).decode()
        if headers.get('sec-websocket-accept') != accept:
            raise ProtocolError('handshake: wrong Sec-WebSocket-Accept')
        if headers.get('sec-websocket-protocol') != SUBPROTOCOL:
            raise ProtocolError(f"handshake: subprotocol {headers.get('sec-websocket-protocol')!r}"
                                f', expected {SUBPROTOCOL!r}')

    def _fill(self):
        chunk = self._sock.recv(1 << 16)
        if not chunk:
            raise ProtocolError('the server closed the connection')
        self._buffer += chunk

    def _frame(self):
        """
        Return the next frame (fin, opcode, payload); nothing is consumed until it is whole.

        So a time-out while a frame is on its way loses nothing: the next call goes on.
        """
        while True:
            frame = _parse_frame(self._buffer)
            if frame is not None:
                fin, opcode, payload, used = frame
                self._buffer = self._buffer[used:]
                return fin, opcode, payload
            self._fill()

    def _send(self, opcode, payload):
        mask = os.urandom(4)                    # a client masks every frame (RFC 6455 5.3)
        n = len(payload)
        if n < 126:
            head = struct.pack('>BB', 0x80 | opcode, 0x80 | n)
        elif n < 1 << 16:
            head = struct.pack('>BBH', 0x80 | opcode, 0x80 | 126, n)
        else:
            head = struct.pack('>BBQ', 0x80 | opcode, 0x80 | 127, n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self._sock.sendall(head + mask + masked)

    def _message(self):
        """Return the next whole message, (opcode, payload); pings answered on the way."""
        while True:
            fin, op, payload = self._frame()
            if op == OP_PING:
                self._send(OP_PONG, payload)
                continue
            if op == OP_PONG:
                continue
            if op == OP_CLOSE:
                raise ProtocolError('the server closed the connection')
            if op != OP_CONTINUATION:
                self._opcode, self._parts = op, []
            self._parts.append(payload)
            if fin:
                parts, self._parts = self._parts, []
                return self._opcode, b''.join(parts)

    # -- Foxglove ---------------------------------------------------------------------------

    def _handle_one(self):
        opcode, payload = self._message()
        if opcode == OP_TEXT:
            op = json.loads(payload)
            if op.get('op') == 'serverInfo':
                self.server_info = op
            elif op.get('op') == 'advertise':
                for channel in op.get('channels', []):
                    self.channels[channel['id']] = channel
            elif op.get('op') == 'status':
                self.statuses.append(op)
                self._resubscribe(op.get('message', ''))
            elif op.get('op') == 'unadvertise':
                for channel_id in op.get('channelIds', []):
                    self.channels.pop(channel_id, None)
        elif opcode == OP_BINARY and payload and payload[0] == MESSAGE_DATA:
            _, subscription, log_time = _HEADER.unpack_from(payload)
            self._messages[subscription].append((log_time, payload[_HEADER.size:]))

    def _until(self, done, timeout, what):
        deadline = time.monotonic() + timeout
        while not done():
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f'{what} within {timeout:g} s')
            self._sock.settimeout(left)
            try:
                self._handle_one()
            except socket.timeout:
                pass
        return done()

    def channel(self, topic, timeout=10.0):
        """Return the channel advertised for topic (waiting for it); TimeoutError if none."""
        def found():
            return next((c for c in self.channels.values() if c['topic'] == topic), None)
        return self._until(found, timeout, f'no channel advertised for {topic}')

    def subscribe(self, channel_id):
        """Subscribe to a channel; return the subscription id."""
        subscription = len(self._subscriptions) + 1
        self._subscriptions[subscription] = channel_id
        self._send_subscribe(subscription, channel_id)
        return subscription

    def _send_subscribe(self, subscription, channel_id):
        self._send(OP_TEXT, json.dumps({'op': 'subscribe', 'subscriptions': [
            {'id': subscription, 'channelId': channel_id}]}).encode())

    def _resubscribe(self, status):
        # foxglove-sdk 0.30 sends a new channel's advertisement before it knows the channel
        # for this client: a subscription that came back too soon is refused. Ask again.
        refused = re.fullmatch(r'Unknown channel ID: (\d+)', status)
        if not refused or int(refused.group(1)) not in self.channels:
            return
        channel_id = int(refused.group(1))
        for subscription, subscribed in self._subscriptions.items():
            if subscribed == channel_id and self._retries[subscription] < MAX_RESUBSCRIBE:
                self._retries[subscription] += 1
                self._send_subscribe(subscription, channel_id)

    def message(self, subscription, timeout=10.0):
        """Return the next (log time in ns, payload) of a subscription; TimeoutError if none."""
        queue = self._messages[subscription]
        self._until(lambda: bool(queue), timeout, f'no message on subscription {subscription}')
        return queue.popleft()


def main(argv=None):
    """Probe a Foxglove WebSocket server: one message from each topic."""
    from .topics import DEFAULT_LIVE_TOPICS
    parser = argparse.ArgumentParser(
        prog='foxglove_probe',
        description='Connect to a Foxglove WebSocket server, subscribe to topics and print '
                    "each one's first message size.")
    parser.add_argument('--host', default='127.0.0.1')
    parser.add_argument('--port', type=int, default=8765)
    parser.add_argument('--topic', action='append', dest='topics',
                        help=f"a topic (repeatable); default {' '.join(DEFAULT_LIVE_TOPICS)}")
    parser.add_argument('--timeout', type=float, default=10.0,
                        help='seconds to wait for each topic (default 10)')
    args = parser.parse_args(argv)
    try:
        client = FoxgloveClient(args.host, args.port, timeout=args.timeout)
    except (OSError, ProtocolError) as error:
        print(f'foxglove_probe: cannot connect to ws://{args.host}:{args.port}: {error}',
              file=sys.stderr)
        return 1
    missing = []
    with client:
        for topic in args.topics or DEFAULT_LIVE_TOPICS:
            try:
                channel = client.channel(topic, args.timeout)
                _, payload = client.message(client.subscribe(channel['id']), args.timeout)
            except (TimeoutError, ProtocolError) as error:
                print(f'{topic}: {error}')
                missing.append(topic)
                continue
            print(f"{topic} ({channel['schemaName']}, {channel['encoding']}): a message of "
                  f'{len(payload):,} bytes')
    return 1 if missing else 0


if __name__ == '__main__':
    sys.exit(main())
