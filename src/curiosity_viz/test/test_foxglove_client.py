# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The stdlib Foxglove client and foxglove_probe against foxglove-sdk's own server (no ROS)."""

import base64
import hashlib
import json
import os
import re
import socket
import struct

from curiosity_viz.foxglove_client import (_GUID, _parse_frame, FoxgloveClient, main,
                                           ProtocolError, SUBPROTOCOL)
import foxglove
import pytest


@pytest.fixture
def server():
    """Start a foxglove-sdk WebSocket server on a free port, with its own context."""
    context = foxglove.Context()
    started = foxglove.start_server(host='127.0.0.1', port=0, context=context, name='test')
    yield started, context
    started.stop()


def _channel(context, topic):
    return foxglove.Channel(topic, message_encoding='cdr', context=context,
                            schema=foxglove.Schema(name='std_msgs/msg/String',
                                                   encoding='ros2msg', data=b'string data'))


def test_a_subscribed_channel_delivers_messages_byte_for_byte(server):
    started, context = server
    channel = _channel(context, '/big')
    with FoxgloveClient(port=started.port, timeout=5) as client:
        advertised = client.channel('/big', timeout=5)
        assert advertised['schemaName'] == 'std_msgs/msg/String'
        assert advertised['encoding'] == 'cdr' and advertised['schemaEncoding'] == 'ros2msg'
        assert client.server_info['name'] == 'test'
        subscription = client.subscribe(advertised['id'])
        # A frame's size (the 64-bit length path) and a small one (the 7-bit path).
        payloads = [os.urandom(230_456), b'x' * 10]
        log_time = None
        for attempt in range(100):
            # The subscription reaches the server some time after it was sent: log until
            # the first message comes back.
            channel.log(payloads[0], log_time=1_000 + attempt)
            try:
                log_time, got = client.message(subscription, timeout=0.1)
                break
            except TimeoutError:
                continue
        assert log_time is not None and got == payloads[0] and log_time >= 1_000
        channel.log(payloads[1], log_time=5)
        while got != payloads[1]:       # copies of the first may still be on their way
            log_time, got = client.message(subscription, timeout=5)
        assert log_time == 5


def test_a_channel_never_advertised_times_out(server):
    started, _ = server
    with FoxgloveClient(port=started.port, timeout=5) as client:
        with pytest.raises(TimeoutError, match='no channel advertised for /none within 0.2 s'):
            client.channel('/none', timeout=0.2)


def test_a_server_that_is_not_foxglove_is_refused():
    import threading
    listener = socket.create_server(('127.0.0.1', 0))

    def answer():
        conn, _ = listener.accept()
        conn.recv(4096)
        conn.sendall(b'HTTP/1.1 400 Bad Request\r\n\r\n')
        conn.close()
    threading.Thread(target=answer, daemon=True).start()
    with pytest.raises(ProtocolError, match="handshake refused: 'HTTP/1.1 400 Bad Request'"):
        FoxgloveClient(port=listener.getsockname()[1], timeout=5)
    listener.close()


def _server_frame(opcode, payload):
    # A server's frame: not masked (RFC 6455 5.1).
    n = len(payload)
    head = bytes([0x80 | opcode, n]) if n < 126 else bytes([0x80 | opcode, 126]) + \
        struct.pack('>H', n)
    return head + payload


def test_a_subscription_refused_as_too_soon_is_sent_again():
    # foxglove-sdk 0.30 can refuse a subscription to a channel it has just advertised
    # ("Unknown channel ID"); the client asks again. A scripted server refuses the first one.
    import threading
    listener = socket.create_server(('127.0.0.1', 0))
    subscribes = []

    def serve():
        conn, _ = listener.accept()
        request = b''
        while b'\r\n\r\n' not in request:
            request += conn.recv(4096)
        key = re.search(rb'Sec-WebSocket-Key: (\S+)', request).group(1)
        accept = base64.b64encode(hashlib.sha1(key + _GUID.encode()).digest())
        conn.sendall(b'HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\n'
                     b'Connection: Upgrade\r\nSec-WebSocket-Accept: ' + accept +
                     f'\r\nSec-WebSocket-Protocol: {SUBPROTOCOL}\r\n\r\n'.encode())
        for op in ({'op': 'serverInfo', 'name': 'scripted'},
                   {'op': 'advertise', 'channels': [{'id': 7, 'topic': '/t', 'encoding': 'cdr',
                                                     'schemaName': 'x/msg/Y', 'schema': ''}]}):
            conn.sendall(_server_frame(1, json.dumps(op).encode()))
        data = b''
        while len(subscribes) < 2:
            data += conn.recv(4096)
            frame = _parse_frame(data)
            if frame is None:
                continue
            data = data[frame[3]:]
            subscribes.append(json.loads(frame[2]))
            if len(subscribes) == 1:
                conn.sendall(_server_frame(1, json.dumps({
                    'op': 'status', 'level': 2, 'message': 'Unknown channel ID: 7'}).encode()))
        conn.sendall(_server_frame(2, struct.pack('<BIQ', 1, 1, 42) + b'payload'))
        conn.recv(4096)                     # the client's close
        conn.close()
    server = threading.Thread(target=serve, daemon=True)
    server.start()
    with FoxgloveClient(port=listener.getsockname()[1], timeout=5) as client:
        subscription = client.subscribe(client.channel('/t', timeout=5)['id'])
        assert client.message(subscription, timeout=5) == (42, b'payload')
        assert client.statuses[0]['message'] == 'Unknown channel ID: 7'
    server.join(timeout=5)
    listener.close()
    assert subscribes == [{'op': 'subscribe', 'subscriptions': [{'id': 1, 'channelId': 7}]}] * 2


def test_the_probe_prints_each_topics_first_message(server, capsys):
    import threading
    started, context = server
    channel = _channel(context, '/probe')
    stop = threading.Event()

    def keep_logging():
        while not stop.wait(0.05):
            channel.log(b'1234')
    logger = threading.Thread(target=keep_logging, daemon=True)
    logger.start()
    try:
        code = main(['--port', str(started.port), '--topic', '/probe', '--timeout', '5'])
    finally:
        stop.set()
        logger.join()
    assert code == 0
    assert capsys.readouterr().out == '/probe (std_msgs/msg/String, cdr): a message of 4 bytes\n'
    code = main(['--port', str(started.port), '--topic', '/none', '--timeout', '0.2'])
    assert code == 1 and 'no channel advertised for /none' in capsys.readouterr().out


def test_the_probe_says_when_nothing_listens(capsys):
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        port = s.getsockname()[1]           # a port nobody listens on, once closed
    assert main(['--port', str(port)]) == 1
    assert f'cannot connect to ws://127.0.0.1:{port}' in capsys.readouterr().err
