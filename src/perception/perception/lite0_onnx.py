# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
EfficientNet-Lite0's feature extractor as an ONNX graph, built from its state dict (no torch).

The graph is `extract_features(x).mean((2, 3))` of efficientnet_lite_pytorch's model: a 3x3
stride-2 stem, 16 MBConv blocks without squeeze-and-excitation (1x1 expansion, depthwise
convolution, 1x1 projection, a skip connection where shape allows), a 1x1 head to 1280
channels, then the global average. Every batch norm (inference form) is folded into the
convolution before it, ReLU6 is Clip(0, 6), a depthwise convolution is a Conv with
group = channels, and the TensorFlow-style "same" padding of the reference (more at the end
than at the start when the total is odd) becomes the Conv's explicit pads.
"""

import functools
import hashlib
import math

import numpy as np

INPUT_SIZE = 224
STEM, HEAD = 32, 1280
BN_EPS = 1e-3
# (repeats, kernel, stride, expand ratio, input filters, output filters) of the seven stages:
# efficientnet_lite_pytorch's efficientnet_lite() block strings, Lite0 (width and depth 1.0).
STAGES = ((1, 3, 1, 1, 32, 16), (2, 3, 2, 6, 16, 24), (2, 5, 2, 6, 24, 40),
          (3, 3, 2, 6, 40, 80), (3, 5, 1, 6, 80, 112), (4, 5, 2, 6, 112, 192),
          (1, 3, 1, 6, 192, 320))
OPSET = 17


class WeightsError(ValueError):
    """The state dict is not EfficientNet-Lite0's (a key missing, unexpected or mis-shaped)."""


def blocks():
    """Yield (kernel, stride, expand ratio, input filters, output filters) of each block."""
    for repeats, kernel, stride, expand, inp, out in STAGES:
        for i in range(repeats):
            yield kernel, stride if i == 0 else 1, expand, inp if i == 0 else out, out


def same_pads(size, kernel, stride):
    """Return (begin, end) padding of TensorFlow's 'SAME' for one spatial axis."""
    total = max((math.ceil(size / stride) - 1) * stride + kernel - size, 0)
    return total // 2, total - total // 2


def expected_shapes():
    """Return {state dict key: shape} of EfficientNet-Lite0 (the classifier included)."""
    shapes = {}

    def conv_bn(conv, bn, out, inp, kernel):
        shapes[conv + '.weight'] = (out, inp, kernel, kernel)
        for name in ('weight', 'bias', 'running_mean', 'running_var'):
            shapes[f'{bn}.{name}'] = (out,)
        shapes[bn + '.num_batches_tracked'] = ()

    conv_bn('_conv_stem', '_bn0', STEM, 3, 3)
    for n, (kernel, _, expand, inp, out) in enumerate(blocks()):
        mid, b = inp * expand, f'_blocks.{n}.'
        if expand != 1:
            conv_bn(b + '_expand_conv', b + '_bn0', mid, inp, 1)
        conv_bn(b + '_depthwise_conv', b + '_bn1', mid, 1, kernel)
        conv_bn(b + '_project_conv', b + '_bn2', out, mid, 1)
    conv_bn('_conv_head', '_bn1', HEAD, STAGES[-1][5], 1)
    shapes['_fc.weight'], shapes['_fc.bias'] = (1000, HEAD), (1000,)
    return shapes


def check_state(state):
    """Raise WeightsError unless ``state`` has exactly Lite0's keys and shapes."""
    shapes = expected_shapes()
    missing = [k for k in shapes if k not in state]
    unexpected = [k for k in state if k not in shapes]
    wrong = [f'{k} {tuple(state[k].shape)} (expected {shapes[k]})' for k in shapes
             if k in state and tuple(state[k].shape) != shapes[k]]
    for label, items in (('missing keys', missing), ('unexpected keys', unexpected),
                         ('wrong shapes', wrong)):
        if items:
            more = f' and {len(items) - 3} more' if len(items) > 3 else ''
            raise WeightsError(f"{label}: {', '.join(items[:3])}{more}")


def fold(state, conv, bn):
    """Return (weight, bias) of convolution ``conv`` with batch norm ``bn`` folded in."""
    w = state[conv + '.weight'].astype(np.float64)
    gamma, beta, mean, var = (state[f'{bn}.{n}'].astype(np.float64)
                              for n in ('weight', 'bias', 'running_mean', 'running_var'))
    scale = gamma / np.sqrt(var + BN_EPS)
    return ((w * scale[:, None, None, None]).astype(np.float32),
            (beta - mean * scale).astype(np.float32))


def build_model(state):
    """Return the onnx ModelProto: input 'image' (1, 3, 224, 224), output 'features' (1, 1280)."""
    import onnx
    from onnx import helper, numpy_helper, TensorProto
    check_state(state)
    nodes, weights = [], [numpy_helper.from_array(np.float32(0.0), 'zero'),
                          numpy_helper.from_array(np.float32(6.0), 'six')]

    def conv(x, name, conv_key, bn_key, size, kernel=1, stride=1, group=1, relu6=True):
        w, b = fold(state, conv_key, bn_key)
        weights.extend([numpy_helper.from_array(w, name + '.w'),
                        numpy_helper.from_array(b, name + '.b')])
        begin, end = same_pads(size, kernel, stride)
        out = name if not relu6 else name + '.conv'
        nodes.append(helper.make_node(
            'Conv', [x, name + '.w', name + '.b'], [out], name=name + '.conv',
            kernel_shape=[kernel, kernel], strides=[stride, stride], group=group,
            pads=[begin, begin, end, end]))
        if relu6:
            nodes.append(helper.make_node('Clip', [out, 'zero', 'six'], [name],
                                          name=name + '.relu6'))
        return name, math.ceil(size / stride)

    x, size = conv('image', 'stem', '_conv_stem', '_bn0', INPUT_SIZE, 3, 2)
    for n, (kernel, stride, expand, inp, out) in enumerate(blocks()):
        b, skip = f'_blocks.{n}.', x
        mid = inp * expand
        if expand != 1:
            x, _ = conv(x, f'b{n}.expand', b + '_expand_conv', b + '_bn0', size)
        x, size_out = conv(x, f'b{n}.dw', b + '_depthwise_conv', b + '_bn1', size, kernel,
                           stride, group=mid)
        x, _ = conv(x, f'b{n}.project', b + '_project_conv', b + '_bn2', size_out,
                    relu6=False)
        # The reference adds the input back only in the repeats of a stage (stride 1, same
        # filters); the first block of each stage changes the filters.
        if stride == 1 and inp == out:
            nodes.append(helper.make_node('Add', [x, skip], [f'b{n}.out'], name=f'b{n}.add'))
            x = f'b{n}.out'
        size = size_out
    x, _ = conv(x, 'head', '_conv_head', '_bn1', size)
    nodes.append(helper.make_node('GlobalAveragePool', [x], ['pooled'], name='pool'))
    nodes.append(helper.make_node('Flatten', ['pooled'], ['features'], name='flatten', axis=1))
    graph = helper.make_graph(
        nodes, 'efficientnet_lite0_features',
        [helper.make_tensor_value_info('image', TensorProto.FLOAT, [1, 3, INPUT_SIZE,
                                                                    INPUT_SIZE])],
        [helper.make_tensor_value_info('features', TensorProto.FLOAT, [1, HEAD])], weights)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid('', OPSET)],
                              producer_name='curious-cozmo perception')
    model.ir_version = 8        # what onnxruntime >= 1.14 reads; opset 17 needs no more
    onnx.checker.check_model(model)
    return model


def file_sha256(path):
    """Return the hex sha256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, 'rb') as stream:
        for chunk in iter(lambda: stream.read(1 << 20), b''):
            digest.update(chunk)
    return digest.hexdigest()


@functools.lru_cache(maxsize=4)
def _model_bytes(path, sha256):
    from perception.pth import read_state_dict
    return build_model(read_state_dict(path)).SerializeToString()


def model_bytes(path):
    """
    Return the serialised ONNX model of the Lite0 weights at ``path``.

    Kept in memory keyed by the file's sha256 (a changed file is rebuilt), never written to
    disk: building takes a fraction of a second and the model is 19 MB.
    """
    return _model_bytes(path, file_sha256(path))
