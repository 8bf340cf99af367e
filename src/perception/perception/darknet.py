# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Darknet .cfg/.weights (YOLOv4, YOLOv4-tiny) as a torch module.

OpenCV 5 removed its Darknet importer (`readNetFromDarknet` raises "Darknet importer has been
removed"), and no package here converts darknet files, so the layers YOLOv4 uses are built here:
convolutional (batch norm folded into the convolution exactly as darknet computes it,
activations linear / leaky / mish / logistic / relu / swish), maxpool (darknet's padding,
SPP included), route (with groups), shortcut, upsample and yolo (box decoding with
scale_x_y). The .weights file is read in darknet's order: header, then per convolution the
biases, [scales, rolling mean, rolling variance], weights; every float must be used.
"""

import numpy as np

SUPPORTED = ('net', 'network', 'convolutional', 'maxpool', 'route', 'shortcut', 'upsample',
             'yolo')


class DarknetError(ValueError):
    """A .cfg or .weights file this module cannot read; the message says where."""


def parse_cfg(text):
    """Return the list of (section type, {key: value}) of a darknet .cfg text."""
    sections = []
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split('#', 1)[0].split(';', 1)[0].strip()
        if not line:
            continue
        if line.startswith('['):
            if not line.endswith(']'):
                raise DarknetError(f'line {number}: unterminated section header {line!r}')
            sections.append((line[1:-1].strip().lower(), {}))
        elif '=' in line and sections:
            key, value = line.split('=', 1)
            sections[-1][1][key.strip()] = value.strip()
        else:
            raise DarknetError(f'line {number}: expected [section] or key=value, got {line!r}')
    if not sections or sections[0][0] not in ('net', 'network'):
        raise DarknetError('the first section must be [net]')
    for index, (kind, _) in enumerate(sections):
        if kind not in SUPPORTED:
            raise DarknetError(f'section {index} [{kind}] is not supported '
                               f'(supported: {", ".join(SUPPORTED)})')
    return sections


def _ints(value):
    return [int(v) for v in value.split(',') if v.strip()]


def build(cfg_text, weights_bytes):
    """Return the Darknet module of a .cfg text with the weights of a .weights file."""
    import torch

    class Darknet(torch.nn.Module):
        """The network; forward returns (N, 5 + classes) rows in net-normalised units."""

        def __init__(self, sections):
            super().__init__()
            net = sections[0][1]
            self.width, self.height = int(net.get('width', 416)), int(net.get('height', 416))
            self.channels = int(net.get('channels', 3))
            self.layers = sections[1:]
            self.convs = torch.nn.ModuleDict()
            self.yolo = {}
            channels, out_channels = self.channels, []
            for index, (kind, options) in enumerate(self.layers):
                if kind == 'convolutional':
                    filters, size = int(options['filters']), int(options.get('size', 1))
                    pad = (size // 2 if int(options.get('pad', 0))
                           else int(options.get('padding', 0)))
                    groups = int(options.get('groups', 1))
                    _check_activation(index, options.get('activation', 'linear'))
                    self.convs[str(index)] = torch.nn.Conv2d(
                        channels, filters, size, int(options.get('stride', 1)), pad,
                        groups=groups, bias=True)
                    channels = filters
                elif kind == 'route':
                    sources = [i if i >= 0 else index + i for i in _ints(options['layers'])]
                    channels = sum(out_channels[i] for i in sources) // int(
                        options.get('groups', 1))
                elif kind == 'yolo':
                    anchors = np.array(_ints(options['anchors']), np.float32).reshape(-1, 2)
                    mask = _ints(options.get('mask', ','.join(map(str, range(len(anchors))))))
                    classes = int(options.get('classes', 80))
                    if channels != len(mask) * (5 + classes):
                        raise DarknetError(f'section {index + 1} [yolo]: the layer before has '
                                           f'{channels} filters, expected {len(mask)} x '
                                           f'(5 + {classes}) = {len(mask) * (5 + classes)}')
                    if int(options.get('new_coords', 0)):
                        raise DarknetError(f'section {index + 1} [yolo]: new_coords=1 is not '
                                           'supported')
                    self.yolo[index] = (anchors[mask], classes,
                                        float(options.get('scale_x_y', 1.0)))
                out_channels.append(channels)

        def load_weights(self, data):
            if len(data) < 16:
                raise DarknetError(f'weights file of {len(data)} bytes has no darknet header')
            major, minor, _ = np.frombuffer(data[:12], np.int32)
            offset = 20 if (major * 10 + minor >= 2 and major < 1000 and minor < 1000) else 16
            floats = np.frombuffer(data[offset:offset + (len(data) - offset) // 4 * 4],
                                   np.float32)
            used = 0

            def take(n):
                nonlocal used
                if used + n > len(floats):
                    raise DarknetError(f'weights file too short: the cfg needs more than its '
                                       f'{len(floats)} floats')
                chunk = floats[used:used + n]
                used += n
                return chunk

            for index, (kind, options) in enumerate(self.layers):
                if kind != 'convolutional':
                    continue
                conv = self.convs[str(index)]
                n = conv.out_channels
                bias = take(n)
                norm = int(options.get('batch_normalize', 0))
                if norm:
                    scale, mean, variance = take(n), take(n), take(n)
                weight = take(conv.weight.numel()).reshape(conv.weight.shape)
                if norm:
                    # Darknet normalises as (x - mean) / (sqrt(var) + 1e-6) * scale + bias:
                    # folded into the convolution exactly.
                    factor = scale / (np.sqrt(variance) + 1e-6)
                    weight = weight * factor[:, None, None, None]
                    bias = bias - mean * factor
                with torch.no_grad():
                    conv.weight.copy_(torch.from_numpy(np.array(weight)))
                    conv.bias.copy_(torch.from_numpy(np.array(bias)))
            if used != len(floats):
                raise DarknetError(f'weights file has {len(floats)} floats, the cfg uses '
                                   f'{used}: it belongs to another network')

        def forward(self, x):
            outputs, rows = [], []
            for index, (kind, options) in enumerate(self.layers):
                if kind == 'convolutional':
                    x = _activation(self.convs[str(index)](x), options.get('activation', 'linear'))
                elif kind == 'maxpool':
                    size = int(options.get('size', 1))
                    stride = int(options.get('stride', 1))
                    total = int(options.get('padding', size - 1))
                    x = torch.nn.functional.pad(x, (total // 2, total - total // 2) * 2,
                                                value=float('-inf'))
                    x = torch.nn.functional.max_pool2d(x, size, stride)
                elif kind == 'route':
                    sources = [i if i >= 0 else index + i for i in _ints(options['layers'])]
                    x = torch.cat([outputs[i] for i in sources], 1)
                    groups = int(options.get('groups', 1))
                    if groups > 1:
                        x = torch.chunk(x, groups, 1)[int(options.get('group_id', 0))]
                elif kind == 'shortcut':
                    source = int(options['from'])
                    x = _activation(x + outputs[source if source >= 0 else index + source],
                                    options.get('activation', 'linear'))
                elif kind == 'upsample':
                    x = torch.nn.functional.interpolate(x, scale_factor=int(options['stride']),
                                                        mode='nearest')
                elif kind == 'yolo':
                    rows.append(self._decode(x, *self.yolo[index]))
                outputs.append(x)
            return torch.cat(rows, 0) if rows else torch.zeros((0, 6))

        def _decode(self, x, anchors, classes, scale_xy):
            batch, _, rows_, cols = x.shape
            p = x[0].reshape(len(anchors), 5 + classes, rows_, cols).permute(0, 2, 3, 1)
            gy, gx = torch.meshgrid(torch.arange(rows_, device=x.device),
                                    torch.arange(cols, device=x.device), indexing='ij')
            xy = torch.sigmoid(p[..., :2]) * scale_xy - 0.5 * (scale_xy - 1)
            cx = (xy[..., 0] + gx) / cols
            cy = (xy[..., 1] + gy) / rows_
            a = torch.as_tensor(anchors, device=x.device)
            w = torch.exp(p[..., 2]) * a[:, 0, None, None] / self.width
            h = torch.exp(p[..., 3]) * a[:, 1, None, None] / self.height
            scores = torch.sigmoid(p[..., 4:])
            return torch.cat([torch.stack([cx, cy, w, h], -1), scores], -1).reshape(
                -1, 5 + classes)

    try:
        cfg_text = cfg_text.decode() if isinstance(cfg_text, bytes) else cfg_text
    except UnicodeDecodeError:
        raise DarknetError('the .cfg file is not text') from None
    sections = parse_cfg(cfg_text)
    try:
        model = Darknet(sections)
    except (KeyError, ValueError) as error:
        if isinstance(error, DarknetError):
            raise
        raise DarknetError(f'bad layer option: {error}') from None
    model.load_weights(weights_bytes)
    return model.eval()


ACTIVATIONS = ('linear', 'leaky', 'mish', 'logistic', 'relu', 'swish')


def _check_activation(index, name):
    if name not in ACTIVATIONS:
        raise DarknetError(f"section {index + 1}: activation '{name}' is not supported "
                           f"(supported: {', '.join(ACTIVATIONS)})")


def _activation(x, name):
    import torch.nn.functional as functional
    if name == 'linear':
        return x
    if name == 'leaky':
        return functional.leaky_relu(x, 0.1)
    if name == 'mish':
        return functional.mish(x)
    if name == 'logistic':
        return x.sigmoid()
    if name == 'relu':
        return functional.relu(x)
    return functional.silu(x)   # swish
