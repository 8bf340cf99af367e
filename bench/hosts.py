# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Two hosts on one machine: two network namespaces joined by one veth pair, nothing else.

Each host has its network (a namespace with `lo` and one end of the veth, no route anywhere
else) and its own /dev/shm (a mount namespace with a tmpfs there), so that Fast DDS between the
two must cross the veth as it would cross a LAN, while the processes of one host still share
memory. `HostPair` makes them, runs commands on either side (nsenter), loses packets on the link
(an nftables netdev egress rule on both veth ends: this kernel has no netem), takes the link
down and up, and deletes everything when it closes. Needs root, iproute2 and util-linux; nft
only for loss and outages. Used by bench/two_hosts.py and test/test_two_hosts.py.
"""

import os
import pathlib
import shutil
import subprocess
import tempfile

SUBNET = '10.213.{}.{}'     # a private /24 per pair, on the veth only


def unavailable():
    """Return why two hosts cannot be made here ('' when they can)."""
    if os.geteuid() != 0:
        return 'network namespaces need root'
    for tool in ('ip', 'nsenter', 'unshare', 'mount'):
        if shutil.which(tool) is None:
            return f'{tool} is not installed'
    probe = f'ccprobe{os.getpid()}'
    made = subprocess.run(['ip', 'netns', 'add', probe], capture_output=True, text=True)
    if made.returncode != 0:
        return f'cannot make a network namespace: {made.stderr.strip()}'
    subprocess.run(['ip', 'netns', 'delete', probe], capture_output=True)
    return ''


def loss_unavailable():
    """Return why packets cannot be lost on the link here ('' when they can)."""
    return '' if shutil.which('nft') else 'nft (Debian package nftables) is not installed'


def _run(*argv, check=True):
    out = subprocess.run(argv, capture_output=True, text=True)
    if check and out.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)}: {out.stderr.strip() or out.stdout.strip()}")
    return out


class HostPair:
    """Hosts 'a' and 'b' (addresses .1 and .2 of a /24 on the veth); a context manager."""

    def __init__(self, multicast=True, tag=None, tcp_rto_min_ms=None):
        tag = tag or f'{os.getpid() % 100000}'
        self.names = {'a': f'cc{tag}a', 'b': f'cc{tag}b'}
        self.veth = {'a': f'cc{tag}va', 'b': f'cc{tag}vb'}
        octet = 1 + os.getpid() % 250
        self.address = {'a': SUBNET.format(octet, 1), 'b': SUBNET.format(octet, 2)}
        self.multicast = multicast
        self.tcp_rto_min_ms = tcp_rto_min_ms      # None: the kernel's (200 ms)
        self._folder = None
        self._mounts = {}
        self._made = []

    def __enter__(self):
        try:
            self._make()
        except Exception:
            self.close()
            raise
        return self

    def __exit__(self, *exc):
        self.close()

    def _make(self):
        self._folder = pathlib.Path(tempfile.mkdtemp(prefix='cc-hosts-'))
        # A private bind mount holds the mount namespaces' handles (unshare --mount=FILE).
        _run('mount', '--bind', str(self._folder), str(self._folder))
        _run('mount', '--make-private', str(self._folder))
        for host, ns in self.names.items():
            _run('ip', 'netns', 'add', ns)
            self._made.append(ns)
        a, b = self.names['a'], self.names['b']
        _run('ip', 'link', 'add', self.veth['a'], 'netns', a, 'type', 'veth',
             'peer', 'name', self.veth['b'], 'netns', b)
        for host, ns in self.names.items():
            dev = self.veth[host]
            _run('ip', '-n', ns, 'link', 'set', 'lo', 'up')
            _run('ip', '-n', ns, 'addr', 'add', f'{self.address[host]}/24', 'dev', dev)
            _run('ip', '-n', ns, 'link', 'set', dev, 'up')
            if self.tcp_rto_min_ms is not None:
                # Per namespace (Linux 6.11+); on older kernels `ip route ... rto_min` does it.
                _run('ip', 'netns', 'exec', ns, 'sysctl', '-q', '-w',
                     f'net.ipv4.tcp_rto_min_us={int(self.tcp_rto_min_ms * 1000)}')
            if self.multicast:
                # Multicast goes out on the veth only (there is no default route).
                _run('ip', '-n', ns, 'route', 'add', '224.0.0.0/4', 'dev', dev)
            handle = self._folder / f'mnt-{host}'
            handle.touch()
            _run('unshare', f'--mount={handle}', '--propagation', 'private', 'mount', '-t',
                 'tmpfs', '-o', 'size=1g', f'cc-shm-{host}', '/dev/shm')
            self._mounts[host] = handle

    def argv(self, host, argv):
        """Return argv wrapped to run on host ('a' or 'b')."""
        return ['nsenter', f'--net=/run/netns/{self.names[host]}',
                f'--mount={self._mounts[host]}', '--', *argv]

    def peer(self, host):
        """Return the other host's address."""
        return self.address['b' if host == 'a' else 'a']

    def lose(self, percent, hook='ingress'):
        """Drop percent % of the packets crossing the veth, either way (0: none)."""
        # hook 'ingress' drops a packet as it arrives at the other end: the sender's stack sent
        # it and learns nothing, as on a link that loses packets. 'egress' drops it as it
        # leaves: the sender's own stack sees the failed send (as when its interface drops
        # packets), and Linux TCP then ends a connection after tcp_retries2 (15) probes 0.5 s
        # apart, about 8 s.
        for host, ns in self.names.items():
            _run('ip', 'netns', 'exec', ns, 'nft', 'delete', 'table', 'netdev', 'ccloss',
                 check=False)
            if percent <= 0:
                continue
            verdict = 'drop' if percent >= 100 else f'numgen random mod 100 < {int(percent)} drop'
            script = (f'table netdev ccloss {{\n chain {hook} {{\n  type filter hook {hook} '
                      f'device {self.veth[host]} priority 0; policy accept;\n  {verdict}\n'
                      ' }\n}\n')
            made = subprocess.run(['ip', 'netns', 'exec', ns, 'nft', '-f', '-'], input=script,
                                  capture_output=True, text=True)
            if made.returncode != 0:
                raise RuntimeError(f'nft on {ns}: {made.stderr.strip()}')

    def bytes_crossed(self):
        """Return the bytes sent from a to b and from b to a so far."""
        out = {}
        for host, ns in self.names.items():
            path = f'/sys/class/net/{self.veth[host]}/statistics/tx_bytes'
            read = _run('ip', 'netns', 'exec', ns, 'cat', path)
            out[host] = int(read.stdout.strip())
        return out

    def close(self):
        """Delete the namespaces, the veth (with them) and the shm mounts."""
        for handle in self._mounts.values():
            _run('umount', str(handle), check=False)
        self._mounts = {}
        for ns in self._made:
            _run('ip', 'netns', 'delete', ns, check=False)
        self._made = []
        if self._folder is not None:
            _run('umount', str(self._folder), check=False)
            shutil.rmtree(self._folder, ignore_errors=True)
            self._folder = None
