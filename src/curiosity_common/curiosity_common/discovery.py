# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The DDS discovery settings of a process, said in one line (for a node waiting for a peer)."""

import os


def discovery_settings(domain_id, environ=None):
    """Return 'ROS_DOMAIN_ID 3, discovery range LOCALHOST, static peers 10.0.0.2' and so on."""
    env = os.environ if environ is None else environ
    scope = env.get('ROS_AUTOMATIC_DISCOVERY_RANGE') or 'unset (SUBNET)'
    parts = [f'ROS_DOMAIN_ID {domain_id}', f'discovery range {scope}']
    peers = [p for p in (env.get('ROS_STATIC_PEERS') or '').split(';') if p.strip()]
    parts.append(f"static peers {', '.join(peers)}" if peers else 'no static peers')
    if env.get('ROS_DISCOVERY_SERVER'):
        parts.append(f"discovery server {env['ROS_DISCOVERY_SERVER']}")
    if env.get('FASTDDS_BUILTIN_TRANSPORTS'):
        parts.append(f"transports {env['FASTDDS_BUILTIN_TRANSPORTS']}")
    return ', '.join(parts)


def what_to_check(environ=None):
    """Return the advice for a peer not found, for these settings."""
    env = os.environ if environ is None else environ
    scope = env.get('ROS_AUTOMATIC_DISCOVERY_RANGE') or 'SUBNET'
    peers = [p for p in (env.get('ROS_STATIC_PEERS') or '').split(';')
             if p.strip() and not p.strip().startswith('127.') and p.strip() != 'localhost']
    advice = 'is that node started, in a shell with the same ROS_DOMAIN_ID'
    if scope == 'LOCALHOST' and not peers:
        advice += ' on this host (a node on another host needs ROS_STATIC_PEERS or SUBNET)'
    elif scope == 'OFF':
        advice += ' (discovery is OFF: this node finds no other)'
    else:
        advice += (', and can both hosts reach each other (the same settings on the other '
                   'host; `ros2 node list` there)')
    return advice + '?'


# Settings that reach other hosts (beside the range and the peers): a run on this host drops them.
WIDE_SETTINGS = ('ROS_DISCOVERY_SERVER', 'ROS_SUPER_CLIENT', 'FASTDDS_BUILTIN_TRANSPORTS')
LOCAL_SETTINGS = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '127.0.0.1'}


# setup.bash's profile for a graph across hosts, and the one it exports on one host beside it.
WIDE_PROFILE, LOCAL_PROFILE = 'fastdds_profile_large_data.xml', 'fastdds_profile.xml'


def wide_profile_in_use(environ):
    """Return True when environ names our profile for other hosts (its TCP transport)."""
    profile = environ.get('FASTRTPS_DEFAULT_PROFILES_FILE', '')
    return os.path.basename(profile) == WIDE_PROFILE


def this_host_only(environ, domain_id):
    """Return a copy of environ with discovery on this host and on domain_id, whatever it held."""
    env = {k: v for k, v in environ.items() if k not in WIDE_SETTINGS}
    env.update(LOCAL_SETTINGS, ROS_DOMAIN_ID=str(domain_id))
    if wide_profile_in_use(env):       # its TCP transport is for other hosts
        profile = env['FASTRTPS_DEFAULT_PROFILES_FILE']
        env['FASTRTPS_DEFAULT_PROFILES_FILE'] = os.path.join(os.path.dirname(profile),
                                                             LOCAL_PROFILE)
    return env
