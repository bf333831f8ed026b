#include "tools/bench_body.h"


#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/parallel.h"
#include "body/fit.h"
#include "motion/contacts.h"
#include "motion/features.h"
#include "motion/foot_lock.h"
#include "synth/dataset.h"
#include "synth/metrics.h"
#include "synth/synthesis_eval.h"
#include "synth/training_run.h"

namespace strider::bench {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Skating (DESIGN.md) of whole motions, as features from their world joints.
// Mean angle, over frames and joints, of the change in each local rotation's
// per-frame rotation (an angular acceleration, degrees per frame²); adds the
// number of terms to `count`.
double rotation_jitter(const std::vector<BodyPose>& poses, long& count) {
  double sum = 0;
  long n = 0;
  for (size_t f = 1; f + 1 < poses.size(); ++f)
    for (int j = 0; j < kSmplJoints; ++j) {
      const Eigen::Matrix3d a = poses[f].rotations[size_t(j)] * poses[f - 1].rotations[size_t(j)].transpose();
      const Eigen::Matrix3d b = poses[f + 1].rotations[size_t(j)] * poses[f].rotations[size_t(j)].transpose();
      sum += Eigen::AngleAxisd(b * a.transpose()).angle() * 180 / 3.14159265358979;
      ++n;
    }
  count += n;
  return sum;
}

// The fitted body's markers (each SMPL joint plus its fitted offset) as a
// 21-joint motion; joints without an SMPL counterpart (hand tips) keep `m`'s.
JointMotion markers_of(const BodyModel& body, const BodyFit& fit, const JointMotion& m) {
  BodyShape shape = shape_body(body, fit.betas);
  JointMotion out = m;
  PosedBody posed;
  for (int t = 0; t < m.frames(); ++t) {
    pose_joints(body, shape, fit.poses[size_t(t)], posed);
    for (int j = 0; j < kJoints; ++j) {
      const int s = kSmplOf21[size_t(j)];
      if (s < 0) continue;
      const Eigen::Vector3d p = posed.joints[size_t(s)] + posed.global_rotations[size_t(s)] * fit.offsets[size_t(j)];
      out.at(t, j) = Vec3(p.x(), p.y(), p.z());
    }
  }
  return out;
}

MotionMetrics skating(const std::vector<JointMotion>& motions) {
  std::vector<Features> fs;
  int length = 0;
  for (auto& m : motions) {
    fs.push_back(compute_features(m));
    length = std::max(length, fs.back().frames());
  }
  return reference_metrics(whole_clip_windows(fs, length));
}
}  // namespace

int bench_body(const std::string& body_path, const std::string& data, int repeat) {
  BodyModel body = read_body_npz(body_path);
  std::printf("body %s: %d vertices, %d faces, %d threads\n", body_path.c_str(), body.vertices(), int(body.faces.rows()),
              thread_count());
  DatasetOptions o;
  o.skeleton_for_subject["35"] = "09.asf";
  std::vector<DatasetClip> clips = load_clips(data, o);
  Split split;
  std::vector<JointMotion> raw, locked, fitted, unsmoothed;
  double jitter = 0, jitter_raw = 0;
  long jitter_n = 0;
  double fit_ms = 0, skin_ms = 0, sum = 0, worst = 0, target_sum = 0, target_worst = 0;
  long frames = 0, joints = 0;
  for (int id : clips_with_role(clips, split, "test")) {
    JointMotion m = integrate_features(clips[size_t(id)].features);
    raw.push_back(m);
    JointMotion l = m;
    lock_feet(l, detect_contacts(m));
    locked.push_back(l);
    auto t0 = Clock::now();
    BodyFit fit = fit_body(body, l);
    fit_ms += ms_since(t0);
    target_sum += fit.mean_error_m * m.frames();
    target_worst = std::max(target_worst, fit.max_error_m);
    JointMotion f = markers_of(body, fit, m);
    for (int t = 0; t < m.frames(); ++t)
      for (int j = 0; j < kJoints; ++j) {
        if (kSmplOf21[size_t(j)] < 0) continue;
        double e = glm::length(f.at(t, j) - m.at(t, j));
        sum += e;
        worst = std::max(worst, e);
        ++joints;
      }
    fitted.push_back(f);
    frames += m.frames();
    // The same fit without the temporal smoothing, side by side.
    FitOptions plain;
    plain.smooth_sigma = 0;
    BodyFit raw_fit = fit_body(body, l, true, nullptr, plain);
    unsmoothed.push_back(markers_of(body, raw_fit, m));
    jitter += rotation_jitter(fit.poses, jitter_n);
    long unused = 0;
    jitter_raw += rotation_jitter(raw_fit.poses, unused);
  }
  // Skinning + normals of one posed frame, median of `repeat`.
  {
    BodyShape shape = shape_body(body, {});
    BodyFit fit = fit_body(body, locked.front());
    PosedBody posed;
    std::vector<double> ms;
    for (int i = 0; i < repeat + 1; ++i) {
      auto t0 = Clock::now();
      pose_body(body, shape, fit.poses[size_t(i) % fit.poses.size()], posed);
      if (i > 0) ms.push_back(ms_since(t0));
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    skin_ms = ms[ms.size() / 2];
  }
  MotionMetrics a = skating(raw), b = skating(locked), c = skating(fitted), d = skating(unsmoothed);
  std::printf("test subjects: %zu clips, %ld frames\n", raw.size(), frames);
  std::printf("skinning + normals: %.2f ms per frame (median of %d)\n", skin_ms, repeat);
  std::printf("fit (shape once, pose per frame): %.3f ms per frame\n", fit_ms / double(frames));
  std::printf("joint-fit error vs its targets (the foot-locked joints): mean %.2f cm, max %.2f cm (target mean <= 2 cm)\n",
              100 * target_sum / double(frames), 100 * target_worst);
  std::printf("fitted body's markers vs the raw mocap (fit + foot locking): mean %.2f cm, max %.2f cm\n",
              100 * sum / double(joints), 100 * worst);
  std::printf("foot skating, cm/s (skate ratio): mocap %.2f (%.3f), foot-locked joints %.2f (%.3f), fitted body %.2f (%.3f)\n",
              a.skate_cm_s, a.skate_ratio, b.skate_cm_s, b.skate_ratio, c.skate_cm_s, c.skate_ratio);
  std::printf("temporal smoothing of the fitted rotations (sigma %.1f frames, then %d LM steps), same clips:\n",
              FitOptions{}.smooth_sigma, FitOptions{}.refine_after_smoothing);
  std::printf("  rotation jitter (mean |angular acceleration|, deg/frame^2): smoothed %.3f, unsmoothed %.3f (ratio %.2f)\n",
              jitter / double(jitter_n), jitter_raw / double(jitter_n), jitter / jitter_raw);
  std::printf("  fitted body skating, cm/s: smoothed %.2f (%.3f), unsmoothed %.2f (%.3f)\n", c.skate_cm_s, c.skate_ratio,
              d.skate_cm_s, d.skate_ratio);
  return 0;
}

}  // namespace strider::bench
