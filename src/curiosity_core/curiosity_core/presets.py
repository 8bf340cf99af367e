# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The experiment presets of the paper, as AgentConfig values: the algorithm's side of a preset.

| preset      | sensory (perception's side)       | competence          | split           |
|-------------|-----------------------------------|---------------------|-----------------|
| baseline    | presence 1 / -1 (1-d)             | Euclidean exp       | best interest   |
| experiment1 | CLIP+ or the default embedder     | cosine              | best interest   |
| experiment2 | CLIP+ or the default embedder     | cosine              | variance cosine |
| experiment3 | SAM + DINOv2 or the defaults      | cosine              | variance cosine |
| experiment2_grounding (ours) | experiment 2's + options | cosine | variance cosine |

All: max region size 30, epsilon-greedy with eps 0.1, progress window 10 (the paper), max depth
20 and LWLR k 10 (Explauto's defaults). The baseline's competence is Explauto's interest-tree
default exp(-min(d, 10)). The embedder is perception's parameter; the sensory dimension is
taken from the first observation (sensory_dim 0) except in the baseline, where a vector that
is not 1-d means perception runs the wrong embedder and every such turn is refused.
experiment2_grounding is ours, not the paper's: experiment 2's algorithm unchanged (the same
tree and run parameters), so that what it changes is only what perception and WAC do with the
turns; those options are the experiment runner's (curiosity_bringup.experiment_plan).

Perception's side of a preset (which detector and embedder) is the experiment runner's
(curiosity_bringup.experiment_plan); the params files config/<preset>.yaml of the curiosity
package only name the preset.
"""

import dataclasses

from curiosity_core.config import AgentConfig

PRESETS = {
    'baseline': {'competence': 'euclidean_exp', 'split_rule': 'best_interest', 'sensory_dim': 1},
    'experiment1': {'competence': 'cosine', 'split_rule': 'best_interest'},
    'experiment2': {'competence': 'cosine', 'split_rule': 'variance_cosine'},
    'experiment3': {'competence': 'cosine', 'split_rule': 'variance_cosine'},
    'experiment2_grounding': {'competence': 'cosine', 'split_rule': 'variance_cosine'},
}
PRESET_NAMES = tuple(PRESETS)
PAPER_PRESET_NAMES = ('baseline', 'experiment1', 'experiment2', 'experiment3')


def preset_config(name, **overrides):
    """Return the AgentConfig of preset name, with overrides applied."""
    if name not in PRESETS:
        raise ValueError(f"parameter 'preset' is '{name}'; expected one of {PRESET_NAMES}")
    return dataclasses.replace(AgentConfig(), **{**PRESETS[name], **overrides})
