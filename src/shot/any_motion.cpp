#include "shot/any_motion.h"

#include "body/amass.h"
#include "body/body_model.h"
#include "motion/clip_checks.h"

namespace strider {

JointMotion load_any_motion(const std::filesystem::path& p, const LoadOptions& options) {
  if (is_amass_npz(p)) {
    BodyModel body = read_body_npz(default_body_path());
    JointMotion m = amass_joints(body, read_amass(p, body, options.array_fps), p.stem().string());
    m.source = p.string();
    check_positions(m, p.string());
    return m;
  }
  return load_motion(p, options);
}

}  // namespace strider
