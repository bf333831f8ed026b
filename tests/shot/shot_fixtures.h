// Small shots the shot tests render: synthetic walks saved as motion files,
// shown as a body and a skeleton, at a few pixels and frames so a whole shot
// takes about a second.
#pragma once
#include <string>

#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "test_support.h"

namespace strider::test {

// Writes walk_a.npz and walk_b.npz (1 s each) into `dir`.
inline void write_walks(const ScratchDir& dir) {
  JointMotion a = walking_motion(60, 1.2, 0.0), b = walking_motion(60, 1.0, 0.6);
  write_motion_npz(dir / "walk_a.npz", a, compute_features(a));
  write_motion_npz(dir / "walk_b.npz", b, compute_features(b));
}

// A two-panel shot of the walks: the body and the skeleton.
inline std::string tiny_shot(const std::string& name, const std::string& extra_output = "") {
  return "[[segment]]\nduration = 1.0\nforward = 1.2\n"
         "[shot]\nname = \"" + name + "\"\nsize = [64, 36]\nspp = 1\nfps = 10\n"
         "[[subject]]\nkind = \"motion\"\nfile = \"walk_a.npz\"\nlabel = \"body\"\n"
         "[[subject]]\nkind = \"motion\"\nfile = \"walk_b.npz\"\nshow = \"skeleton\"\nlabel = \"skeleton\"\n"
         "[output]\nstrip = 3\nsequence = 3\nvideo = []\n" + extra_output;
}

}  // namespace strider::test
