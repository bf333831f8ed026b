#!/usr/bin/env python3
"""Writes scenes/examples/mdm_results.npy: an MDM-style results.npy (what
MDM's sample scripts save: np.save of a dict, a pickled object array) made
from strider's own synthesis, so the example holds no capture data.

    /usr/bin/python3 tools/make_mdm_example.py     (needs python3-numpy)

Sample 0 is scenes/examples/tae_16_15_smpl22.npy (strider's TransformerAE on
16_15's control, smpl22, 20 fps); sample 1 is the same stopped early, as MDM
pads shorter samples to the longest with its last frames and says how long
each is in `lengths`.
"""
import os
import numpy as np

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
joints = np.load(os.path.join(root, "scenes", "examples", "tae_16_15_smpl22.npy"))  # (T, 22, 3)
frames = joints.shape[0]
short = frames - 40
padded = joints.copy()
padded[short:] = joints[short - 1]
motion = np.stack([joints, padded]).transpose(0, 2, 3, 1).astype(np.float32)  # (N, 22, 3, T), MDM's order
results = {
    "motion": motion,
    "text": ["a person walks and turns (strider's TransformerAE on CMU 16_15's control)",
             "the same walk, two seconds shorter"],
    "lengths": np.array([frames, short]),
    "num_samples": 2,
    "num_repetitions": 1,
}
np.save(os.path.join(root, "scenes", "examples", "mdm_results.npy"), results)
print("wrote scenes/examples/mdm_results.npy:", motion.shape, "lengths", results["lengths"].tolist())
