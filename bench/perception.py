# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Benchmark of the perception back-ends: milliseconds per 320x240 frame on this machine.

    python bench/perception.py [--frames 30] [--threads 1] [--device cpu] [--quick]
                               [--clip-model DIR] [--dinov2-model DIR] [--sam-checkpoint PTH]
                               [--yolo-cfg CFG --yolo-weights WEIGHTS]

Frames are synthetic arena views (perception.synthetic: scikit-learn's photos pasted on the
white, reddish arena), half with an object and half empty. Each back-end is timed alone
(detector: detect(frame); embedder: embed(frame, detection) of one object), then the default
pipeline end to end. Every line says where its weights came from:

- real: the checkpoint itself (EfficientNet-Lite0's bundled ImageNet weights, or a path given);
- architecture: the published architecture (CLIP ViT-B/32, DINOv2-small, SAM ViT-B) with
  random weights, saved and loaded back through the back-end's loader; the time is that of the
  real model, the vectors are meaningless;
- toy: a generated two-convolution darknet net at 64x64 (no YOLOv4 .cfg/.weights ship
  offline), run through OpenCV DNN like a real one: the time is no YOLOv4 figure, only this
  back-end's overhead (blob, forward, decoding, NMS).
"""

import argparse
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

TARGET_MS = 40.0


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


def timed(function, inputs, warm_up=2):
    """Return the per-call times (ms) of ``function`` over ``inputs``, after a warm-up."""
    for item in inputs[:warm_up]:
        function(item)
    times = []
    for item in inputs:
        start = time.perf_counter()
        function(item)
        times.append((time.perf_counter() - start) * 1e3)
    return times


def report(name, times, weights, note=''):
    """Print one line: median and 90th percentile."""
    p90 = float(np.percentile(times, 90))
    print(f'{name:<34} {statistics.median(times):9.1f} {p90:9.1f}  {len(times):4d}  '
          f'{weights}{"; " + note if note else ""}', flush=True)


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
    parser.add_argument('--device', default='cpu')
    parser.add_argument('--quick', action='store_true',
                        help='skip the SAM ViT-B architecture (tens of seconds per frame on CPU)')
    parser.add_argument('--sam-points', type=int, default=8, help='SAM points per side')
    for name in ('clip-model', 'dinov2-model', 'sam-checkpoint', 'yolo-cfg', 'yolo-weights'):
        parser.add_argument('--' + name, default='')
    args = parser.parse_args()

    import torch
    from conftest import TINY_SAM, TINY_YOLO_CFG, tiny_yolo_weights
    torch.set_num_threads(args.threads)
    print(f'perception bench: {args.frames} synthetic 320x240 frames, torch {torch.__version__} '
          f'on {args.device}, {torch.get_num_threads()} thread(s), {os.cpu_count()} CPUs, '
          f'load {os.getloadavg()[0]:.1f}')
    print(f'{"back-end":<34} {"median ms":>9} {"p90 ms":>9}  {"n":>4}  weights')
    inputs = frames(args.frames)
    objects = [f for i, f in enumerate(inputs) if i % 2 == 0]
    detection = from_box(inputs[0], 100, 80, 210, 160, 1.0)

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
                sam_model_type=model_type, sam_points_per_side=args.sam_points, **base)).detector
            report(f'detector sam {model_type}', timed(detector.detect, objects[:2], warm_up=1),
                   kind, f'{args.sam_points}x{args.sam_points} points')

        def embed_time(embedder):
            return timed(lambda frame: embedder.embed(frame, detection), inputs)

        default = Perception.from_config(PerceptionConfig(**base))
        report('embedder efficientnet (1280-d)', embed_time(default.embedder), 'real (ImageNet)')
        clip_path, dino_path = (args.clip_model, args.dinov2_model)
        if not (clip_path and dino_path):
            made = architecture_models(tmp)
            clip_path, dino_path = clip_path or made[0], dino_path or made[1]
        for name, field, path, given in (('clip', 'clip_model', clip_path, args.clip_model),
                                         ('dinov2', 'dinov2_model', dino_path, args.dinov2_model)):
            embedder = Perception.from_config(PerceptionConfig(
                embedder=name, **{field: str(path)}, **base)).embedder
            report(f'embedder {name} ({embedder.dimension}-d)', embed_time(embedder),
                   'real' if given else 'architecture (' + pathlib.Path(path).name + ')')
        report('embedder presence (1-d)', embed_time(threshold.embedder), 'none needed')

        times = timed(default.perceive, inputs)
        obj_times = [t for i, t in enumerate(times) if i % 2 == 0]
        report('pipeline threshold+efficientnet', times, 'real', 'all frames')
        report('  frames with an object', obj_times, 'real',
               f'target < {TARGET_MS:.0f} ms: '
               + ('met' if statistics.median(obj_times) < TARGET_MS else 'NOT met'))


if __name__ == '__main__':
    main()
