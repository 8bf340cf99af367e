# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Benchmark of the perception back-ends: milliseconds per 320x240 frame on this machine.

    python bench/perception.py [--frames 30] [--threads 1] [--onnx-threads 1] [--device cpu]
                               [--quick] [--clip-model DIR] [--dinov2-model DIR]
                               [--sam-checkpoint PTH] [--yolo-cfg CFG --yolo-weights WEIGHTS]

Frames are synthetic arena views (perception.synthetic: scikit-learn's photos pasted on the
white, reddish arena), half with an object and half empty. Each back-end is timed alone
(detector: detect(frame); embedder: embed(frame, detection) of one object), the default
pipeline end to end (threshold + efficientnet on ONNX Runtime) against the target of 10 ms a
frame (median), and then the torch back-ends. Without torch (the light install) these are
left out, and said so; with it, EfficientNet's torch runtime is timed too and its vectors
compared with the ONNX runtime's (cosine, max |difference|). Each line gives the wall time
(median, 90th percentile) and the process's CPU time (median) a call took, and where its
weights came from:

- real: the checkpoint itself (EfficientNet-Lite0's bundled ImageNet weights, or a path given);
- architecture: the published architecture (CLIP ViT-B/32, DINOv2-small, SAM ViT-B) with
  random weights, saved and loaded back through the back-end's loader; the time is that of the
  real model, the vectors are meaningless;
- toy: a generated two-convolution darknet net at 64x64 (no YOLOv4 .cfg/.weights ship
  offline), run through OpenCV DNN like a real one: the time is no YOLOv4 figure, only this
  back-end's overhead (blob, forward, decoding, NMS).
"""

import argparse
import importlib.metadata
import importlib.util
import os
import pathlib
import statistics
import sys
import tempfile
import time

import cv2
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'src' / 'perception'))
sys.path.insert(0, str(ROOT / 'src' / 'curiosity_common'))
sys.path.insert(0, str(ROOT / 'src' / 'perception' / 'test'))
os.environ.setdefault('HF_HUB_OFFLINE', '1')
os.environ.setdefault('TRANSFORMERS_OFFLINE', '1')

from perception.detection import from_box  # noqa: E402
from perception.pipeline import Perception, PerceptionConfig  # noqa: E402
from perception.synthetic import arena_frame  # noqa: E402

TARGET_MS = 10.0           # the default pipeline, median over all frames


def frames(count, seed=0):
    """Return ``count`` frames: objects of both photos at several poses, and empty views."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        if i % 2:
            out.append(arena_frame(rng, None)[0])
        else:
            photo = ('china.jpg', 'flower.jpg')[(i // 2) % 2]
            centre = (int(rng.integers(60, 260)), int(rng.integers(60, 180)))
            size = (int(rng.integers(50, 130)), int(rng.integers(40, 100)))
            out.append(arena_frame(rng, photo, centre, size)[0])
    return out


class Times(list):
    """Wall times (ms) of the calls, with the process's CPU times (ms) of the same calls."""

    cpu = ()


def timed(function, inputs, warm_up=2):
    """Return the per-call Times of ``function`` over ``inputs``, after a warm-up."""
    for item in inputs[:warm_up]:
        function(item)
    times, cpu = Times(), []
    for item in inputs:
        start, start_cpu = time.perf_counter(), time.process_time()
        function(item)
        times.append((time.perf_counter() - start) * 1e3)
        cpu.append((time.process_time() - start_cpu) * 1e3)
    times.cpu = cpu
    return times


def report(name, times, weights, note=''):
    """
    Print one line: median and 90th percentile of the wall time, median CPU time.

    On a machine shared with other work the wall time grows with the load and the CPU time
    (all of this process's threads) much less, so both are shown.
    """
    p90 = float(np.percentile(times, 90))
    cpu = statistics.median(times.cpu) if len(times.cpu) else float('nan')
    print(f'{name:<34} {statistics.median(times):9.1f} {p90:9.1f} {cpu:7.1f}  '
          f'{len(times):4d}  {weights}{"; " + note if note else ""}', flush=True)


def cosine(a, b):
    """Return the cosine similarity of two vectors."""
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))


def architecture_models(folder):
    """Save published-architecture CLIP / DINOv2 configs with random weights; return paths."""
    from transformers import (CLIPVisionConfig, CLIPVisionModelWithProjection, Dinov2Config,
                              Dinov2Model)
    from transformers.utils import logging as hf_logging
    hf_logging.disable_progress_bar()
    clip = CLIPVisionConfig(hidden_size=768, intermediate_size=3072, num_hidden_layers=12,
                            num_attention_heads=12, image_size=224, patch_size=32,
                            projection_dim=512)
    CLIPVisionModelWithProjection(clip).save_pretrained(folder / 'clip-vit-b32')
    dino = Dinov2Config(hidden_size=384, intermediate_size=1536, num_hidden_layers=12,
                        num_attention_heads=6, image_size=518, patch_size=14)
    Dinov2Model(dino).save_pretrained(folder / 'dinov2-small')
    return folder / 'clip-vit-b32', folder / 'dinov2-small'


def main():
    """Run the benchmark and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--frames', type=int, default=30)
    parser.add_argument('--threads', type=int, default=1, help='torch threads (node default 1)')
    parser.add_argument('--onnx-threads', type=int, default=1,
                        help='ONNX Runtime intra-op threads (node default 1)')
    parser.add_argument('--device', default='cpu')
    parser.add_argument('--quick', action='store_true',
                        help='skip the SAM ViT-B architecture (tens of seconds per frame on CPU)')
    parser.add_argument('--sam-points', type=int, default=8, help='SAM points per side')
    for name in ('clip-model', 'dinov2-model', 'sam-checkpoint', 'yolo-cfg', 'yolo-weights'):
        parser.add_argument('--' + name, default='')
    args = parser.parse_args()

    import onnxruntime
    from conftest import TINY_SAM, TINY_YOLO_CFG, tiny_yolo_weights
    # torch is imported only once the default pipeline is timed: the node does not import it
    # for that pipeline, and a process that ran torch models first runs it slower.
    has_torch = importlib.util.find_spec('torch') is not None
    torch_note = (f"torch {importlib.metadata.version('torch')}, {args.threads} thread(s)"
                  if has_torch else 'no torch (its back-ends left out)')
    print(f'perception bench: {args.frames} synthetic 320x240 frames on {args.device}, '
          f'onnxruntime {onnxruntime.__version__}, {args.onnx_threads} thread(s); '
          f'{torch_note}; {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}')
    print(f'{"back-end":<34} {"median ms":>9} {"p90 ms":>9} {"cpu ms":>7}  {"n":>4}  weights')
    inputs = frames(args.frames)
    objects = [f for i, f in enumerate(inputs) if i % 2 == 0]
    detection = from_box(inputs[0], 100, 80, 210, 160, 1.0)

    def embed_time(embedder):
        return timed(lambda frame: embedder.embed(frame, detection), inputs)

    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        base = dict(device=args.device)

        threshold = Perception.from_config(PerceptionConfig(embedder='presence', **base))
        report('detector threshold', timed(threshold.detector.detect, inputs), 'none needed')

        if args.yolo_cfg:
            cfg, weights, kind = args.yolo_cfg, args.yolo_weights, 'real'
        else:
            cfg, weights, kind = tmp / 'toy.cfg', tmp / 'toy.weights', 'toy'
            cfg.write_text(TINY_YOLO_CFG)
            weights.write_bytes(tiny_yolo_weights())
        yolo = Perception.from_config(PerceptionConfig(
            detector='yolo', embedder='presence', yolo_cfg=str(cfg), yolo_weights=str(weights),
            **base))
        report('detector yolo (OpenCV DNN)', timed(yolo.detector.detect, inputs),
               kind + (' (no YOLOv4 figure)' if kind == 'toy' else ''),
               f'{yolo.detector.width}x{yolo.detector.height} input, '
               f'{cv2.getNumThreads()} OpenCV thread(s)')

        default = Perception.from_config(PerceptionConfig(onnx_threads=args.onnx_threads,
                                                          **base))
        report('embedder efficientnet onnx (1280-d)', embed_time(default.embedder),
               'real (ImageNet)', f'ONNX Runtime, {args.onnx_threads} thread(s)')
        report('embedder presence (1-d)', embed_time(threshold.embedder), 'none needed')

        times = timed(default.perceive, inputs)
        obj_times = Times(t for i, t in enumerate(times) if i % 2 == 0)
        obj_times.cpu = [t for i, t in enumerate(times.cpu) if i % 2 == 0]
        report('pipeline threshold+efficientnet', times, 'real',
               f'all frames; target <= {TARGET_MS:.0f} ms: '
               + ('met' if statistics.median(times) <= TARGET_MS else 'NOT met'))
        report('  frames with an object', obj_times, 'real')

        if not has_torch:
            print(f'{"sam, clip, dinov2, eff. torch":<34} {"-":>9} {"-":>9} {"-":>7}  '
                  f'{0:4d}  skipped: no torch')
            return
        import torch
        torch.set_num_threads(args.threads)

        eager = Perception.from_config(PerceptionConfig(efficientnet_runtime='torch', **base))
        report('embedder efficientnet torch', embed_time(eager.embedder), 'real (ImageNet)',
               f'eager PyTorch, {torch.get_num_threads()} thread(s)')
        crops = [(f, d) for f in inputs for d in [default.detector.detect(f)] if d is not None]
        crops.append((inputs[0], detection))
        pairs = [(default.embedder.embed(f, d), eager.embedder.embed(f, d)) for f, d in crops]
        cosines = [cosine(a, b) for a, b in pairs]
        print(f'  onnx vs torch over {len(pairs)} crops: cosine min {min(cosines):.7f}, '
              f'median {statistics.median(cosines):.7f}; max |difference| '
              f'{max(float(np.abs(a - b).max()) for a, b in pairs):.2e}', flush=True)

        clip_path, dino_path = (args.clip_model, args.dinov2_model)
        if not (clip_path and dino_path):
            made = architecture_models(tmp)
            clip_path, dino_path = clip_path or made[0], dino_path or made[1]
        for name, field, path, given in (('clip', 'clip_model', clip_path, args.clip_model),
                                         ('dinov2', 'dinov2_model', dino_path,
                                          args.dinov2_model)):
            embedder = Perception.from_config(PerceptionConfig(
                embedder=name, **{field: str(path)}, **base)).embedder
            report(f'embedder {name} ({embedder.dimension}-d)', embed_time(embedder),
                   'real' if given else 'architecture (' + pathlib.Path(path).name + ')')

        from segment_anything.build_sam import _build_sam
        from perception import sam
        sam.ARCHITECTURES['bench_tiny'] = TINY_SAM
        cases = [('sam', args.sam_checkpoint, 'vit_b', 'real')] if args.sam_checkpoint else []
        if not args.sam_checkpoint:
            path = tmp / 'sam_tiny.pth'
            torch.save(_build_sam(**TINY_SAM).state_dict(), path)
            cases.append(('sam', str(path), 'bench_tiny', 'toy (16-d, 1-layer encoder)'))
            if not args.quick:
                path = tmp / 'sam_vit_b.pth'
                torch.save(_build_sam(**sam.ARCHITECTURES['vit_b']).state_dict(), path)
                cases.append(('sam', str(path), 'vit_b', 'architecture (ViT-B)'))
        for _, path, model_type, kind in cases:
            detector = Perception.from_config(PerceptionConfig(
                detector='sam', embedder='presence', sam_checkpoint=path,
                sam_model_type=model_type, sam_points_per_side=args.sam_points,
                **base)).detector
            report(f'detector sam {model_type}', timed(detector.detect, objects[:2], warm_up=1),
                   kind, f'{args.sam_points}x{args.sam_points} points')


if __name__ == '__main__':
    main()
