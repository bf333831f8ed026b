#!/usr/bin/python3
"""Cross-check a strider motion .npz with numpy (independent of strider's reader).

Usage: tools/check_npz.py MOTION.npz
Loads the archive with numpy.load, checks shapes, dtypes and the feature
layout of DESIGN.md against the world joints, and prints a summary.
Exits 0 when consistent, 1 otherwise, 77 when numpy is not installed
(Debian: apt-get install python3-numpy; a cross-check, never a dependency).
"""
import sys

try:
    import numpy as np
except ImportError:
    print("numpy not installed: skipping (apt-get install python3-numpy)")
    sys.exit(77)


def main(path):
    z = np.load(path)
    f, j, c = z["features"], z["joints"], z["contacts"]
    n = f.shape[0]
    assert f.shape == (n, 73) and f.dtype == np.float32, f.shape
    assert j.shape == (n, 21, 3) and j.dtype == np.float32, j.shape
    assert c.shape == (n, 4) and c.dtype == np.uint8, c.shape
    assert float(z["fps"]) == 60.0
    assert list(z["parents"]) == [-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 11, 11, 13, 14, 15, 11, 17, 18, 19]
    assert str(z["joint_names"]).split(",")[0] == "hips"
    assert np.all(f[:, 0:3] == 0), "root of its own frame must be (0,0,0)"
    assert np.array_equal(f[:, 69:73].astype(np.uint8), c), "contacts must match features[69:73]"
    # Integrate the root like DESIGN.md says and compare with the world joints.
    heading = float(z["start_heading"])
    pos = np.array(z["start_position"], dtype=np.float64)
    worst = 0.0
    for t in range(n):
        s, co = np.sin(heading), np.cos(heading)
        rot = np.array([[co, 0, s], [0, 1, 0], [-s, 0, co]])  # about +Y
        local = f[t, 3:66].reshape(21, 3).astype(np.float64)
        world = local @ rot.T + pos
        worst = max(worst, float(np.abs(world - j[t]).max()))
        heading += f[t, 68]
        s, co = np.sin(heading), np.cos(heading)
        rot = np.array([[co, 0, s], [0, 1, 0], [-s, 0, co]])
        pos = pos + rot @ np.array([f[t, 66], 0.0, f[t, 67]])
    print(f"{path}: {n} frames, source {z['source']}, worst integration vs joints {worst:.2e} m")
    return 0 if worst < 1e-2 else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
