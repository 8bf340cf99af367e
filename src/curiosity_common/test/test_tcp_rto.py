# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""tcp_rto: which minimum the environment asks for, and the sockets of this process it reaches."""

import os
import socket

from curiosity_common import tcp_rto
from curiosity_common.discovery import LOCAL_PROFILE, WIDE_PROFILE
import pytest


def test_the_minimum_is_ours_with_the_large_data_profile_and_the_kernels_otherwise():
    assert tcp_rto.rto_min_ms({}) is None
    assert tcp_rto.rto_min_ms({'FASTRTPS_DEFAULT_PROFILES_FILE': f'/ws/{LOCAL_PROFILE}'}) is None
    wide = {'FASTRTPS_DEFAULT_PROFILES_FILE': f'/ws/{WIDE_PROFILE}'}
    assert tcp_rto.rto_min_ms(wide) == tcp_rto.DEFAULT_MS == 10.0
    assert tcp_rto.rto_min_ms({**wide, tcp_rto.VARIABLE: '0'}) is None
    assert tcp_rto.rto_min_ms({tcp_rto.VARIABLE: '25'}) == 25.0       # any profile
    assert tcp_rto.rto_min_ms({**wide, tcp_rto.VARIABLE: ' '}) == 10.0


@pytest.mark.parametrize('text', ['abc', '4', '201', 'nan', '-10'])
def test_a_bad_minimum_is_refused_naming_the_variable_and_the_range(text):
    with pytest.raises(ValueError, match=f"CURIOSITY_TCP_RTO_MIN_MS is '{text}'; expected a "
                                         'time in ms from 5 to 200, or 0'):
        tcp_rto.rto_min_ms({tcp_rto.VARIABLE: text})


def _tuner(milliseconds):
    try:
        return tcp_rto.RtoTuner(milliseconds)
    except tcp_rto.Unsupported as error:
        pytest.skip(f'{error.strerror} (this kernel: {os.uname().release})')


def _rto_us(sock):
    return sock.getsockopt(socket.IPPROTO_TCP, tcp_rto.TCP_RTO_MIN_US)


def test_every_tcp_socket_of_the_process_gets_it_once_and_nothing_else_is_touched():
    tuner = _tuner(20.0)
    assert tuner.milliseconds >= 20.0          # what the kernel made of it (its clock's ticks)
    tuner.tune()                               # whatever this process held before the test
    listener = socket.create_server(('127.0.0.1', 0))
    client = socket.create_connection(listener.getsockname())
    accepted, _ = listener.accept()
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    left, right = socket.socketpair()          # AF_UNIX stream sockets
    descriptors = len(os.listdir('/proc/self/fd'))
    try:
        kernels = _rto_us(client)
        assert tuner.tune() == 3                # the listener, the client, the accepted one
        for sock in (listener, client, accepted):
            assert _rto_us(sock) == int(tuner.milliseconds * 1000) != kernels
        assert tuner.tune() == 0                # each once
        assert len(os.listdir('/proc/self/fd')) == descriptors   # no duplicate left open
        late = socket.create_connection(listener.getsockname())
        late_accepted, _ = listener.accept()
        try:
            # The accepted one inherits it from its listener; the new client is found.
            assert _rto_us(late_accepted) == int(tuner.milliseconds * 1000)
            assert tuner.tune() == 2
            assert _rto_us(late) == int(tuner.milliseconds * 1000)
        finally:
            late.close()
            late_accepted.close()
        client.send(b'still open')
        assert accepted.recv(16) == b'still open'
    finally:
        for sock in (listener, client, accepted, udp, left, right):
            sock.close()


def test_a_value_the_kernel_refuses_says_so():
    _tuner(10.0)
    with pytest.raises(ValueError, match='the kernel refuses a minimum TCP retransmission '
                                         'time-out of 0.001 ms'):
        tcp_rto.RtoTuner(0.001)
