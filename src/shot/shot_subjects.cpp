#include "shot/shot_subjects.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "body/amass.h"
#include "core/error.h"
#include "core/log.h"
#include "motion/contacts.h"
#include "motion/features.h"
#include "motion/foot_lock.h"
#include "shot/any_motion.h"
#include "synth/synthesizer.h"

namespace strider {
namespace {

// A motion's name as a panel label: an MDM prompt can hold any text, and a
// label is drawn in every frame, so control characters become spaces and a
// long one is cut.
std::string panel_label_of(const std::string& name) {
  std::string label;
  for (char ch : name) label += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? ' ' : ch;
  return label.size() > 60 ? label.substr(0, 57) + "..." : label;
}

std::filesystem::path beside_or_source(const std::filesystem::path& here, const std::filesystem::path& in_source) {
  std::error_code ec;
  if (std::filesystem::exists(here, ec)) return here;
  return std::filesystem::path(STRIDER_SOURCE_DIR) / in_source;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Synthesizers are costly to load (motion matching reads every training clip),
// so a process keeps one per kind and paths: a batch loads each once.
// Synthesis only reads a synthesizer, so the shots of `batch --jobs N` share
// it without a lock. Locks guard only the lookup and each entry's one load
// (a shot waiting for one kind does not wait for another kind's load).
struct CachedSynthesizer {
  std::mutex loading;
  std::shared_ptr<const Synthesizer> synth;
};

std::shared_ptr<const Synthesizer> cached_synthesizer(const std::string& kind, const ShotPaths& paths) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<CachedSynthesizer>> cache;
  CachedSynthesizer* entry;
  {
    std::lock_guard lock(mutex);
    auto& e = cache[kind + "|" + paths.models.string() + "|" + paths.data.string()];
    if (!e) e = std::make_unique<CachedSynthesizer>();
    entry = e.get();
  }
  std::lock_guard lock(entry->loading);
  if (!entry->synth) {
    SynthesizerPaths sp;
    sp.models = paths.models;
    sp.data = paths.data;
    sp.data_options.skeleton_for_subject["35"] = "09.asf";
    sp.data_options.read_clip = [](const std::filesystem::path& p, const LoadOptions& lo) { return load_any_motion(p, lo); };
    log_info("loading the " + kind + " synthesizer from " + paths.models.string() +
             (kind == "nn" ? " and its clips from " + paths.data.string() : ""));
    entry->synth = std::make_shared<const Synthesizer>(kind, sp);
  }
  return entry->synth;
}

}  // namespace

ShotPaths default_shot_paths() {
  return {beside_or_source("models", "models"), beside_or_source("../shared/mocap/cmu", "../shared/mocap/cmu")};
}

PreparedSubjects prepare_subjects(const ShotSpec& shot, const ShotPaths& paths) {
  PreparedSubjects out;
  std::map<std::filesystem::path, std::shared_ptr<const BodyModel>> bodies;
  for (size_t i = 0; i < shot.subjects.size(); ++i) {
    const SubjectSpec& spec = shot.subjects[i];
    SubjectMotion s;
    s.spec = spec;
    auto t0 = std::chrono::steady_clock::now();
    const std::string& kind = spec.kind;
    // A file of SMPL parameters (AMASS's layout) is posed from them rather
    // than refit to its joints, unless the shot asks to lock its feet or fix
    // its shape (docs/bring-your-own.md).
    const bool own_pose = shows_clip(kind) && !spec.motion && !spec.betas && !(spec.lock_feet_given && spec.lock_feet) &&
                          is_amass_npz(spec.file);
    std::optional<AmassMotion> own;
    if (own_pose) {
      auto& body = bodies[spec.body];
      if (!body) body = std::make_shared<const BodyModel>(read_body_npz(spec.body));
      own = read_amass(spec.file, *body, spec.array_fps);
      s.motion = amass_joints(*body, *own, spec.file.stem().string());
      s.motion.source = spec.file.string();
      if (kind == "motion" && !spec.label_given) s.spec.label = panel_label_of(s.motion.name);
    } else if (shows_clip(kind)) {
      LoadOptions lo;
      lo.sample = spec.sample;
      lo.layout = spec.layout, lo.up = spec.up, lo.array_fps = spec.array_fps, lo.metres_per_unit = spec.metres_per_unit;
      s.motion = spec.motion ? *spec.motion : load_any_motion(spec.file, lo);
      if (kind == "motion" && !spec.label_given && !s.motion.name.empty()) s.spec.label = panel_label_of(s.motion.name);
      if (std::abs(s.motion.fps - 60) > 1e-6) fail({spec.file.string()}, "expected a 60 fps motion");
    } else {
      std::shared_ptr<const Synthesizer> synth = cached_synthesizer(kind, paths);
      SynthesisOptions o;
      o.lock_feet = spec.lock_feet;
      o.constrain.enabled = spec.constrain;
      o.phase_from_control = replays_capture(shot.control);
      Synthesis result = synth->synthesize(control_matrix(shot.control), o);
      place_start(result.features, shot.control);
      s.motion = integrate_features(result.features);
      s.motion.name = kind;
      s.motion.source = shot.file.string();
    }
    s.contacts = detect_contacts(s.motion);
    if (spec.lock_feet && shows_clip(kind) && !own_pose) lock_feet(s.motion, s.contacts);
    s.synth_seconds = seconds_since(t0);
    if (spec.show != ShowMode::Skeleton) {
      auto t1 = std::chrono::steady_clock::now();
      auto& body = bodies[spec.body];
      if (!body) body = std::make_shared<const BodyModel>(read_body_npz(spec.body));
      if (spec.betas && spec.betas->size() > size_t(body->shapes()))
        fail(Where{shot.file.string(), spec.line, "subject[" + std::to_string(i) + "].betas"},
             "the body " + spec.body.string() + " has " + std::to_string(body->shapes()) + " shapes, " +
                 std::to_string(spec.betas->size()) + " betas given");
      s.body = body;
      std::vector<double> betas;
      if (spec.betas) {
        betas = *spec.betas;
        betas.resize(size_t(body->shapes()), 0.0);
      }
      // Fit only as far as the shot renders (a quick look at 2 s of a long clip fits 2 s).
      JointMotion fitted = s.motion;
      if (shot.end_s >= 0) {
        const int keep = std::clamp(int(std::lround(shot.end_s * 60)) + 1, 1, s.motion.frames());
        fitted.positions.resize(size_t(keep) * kJoints);
      }
      if (own) {
        s.fit.betas = amass_betas_for(*body, *own);  // the joints' shape (body/amass.h)
        s.fit.poses = own->poses;
        s.posed_from_parameters = true;
      } else {
        s.fit = fit_body(*body, fitted, true, spec.betas ? &betas : nullptr);
      }
      s.shape = shape_body(*body, s.fit.betas);
      s.fit_seconds = seconds_since(t1);
    }
    out.frames = std::max(out.frames, s.motion.frames());
    out.subjects.push_back(std::move(s));
  }
  return out;
}

PosedBody posed_body(const SubjectMotion& s, int frame) {
  PosedBody posed;
  const int f = std::min(subject_frame(s, frame), int(s.fit.poses.size()) - 1);
  pose_body(*s.body, s.shape, s.fit.poses[size_t(f)], posed);
  return posed;
}

}  // namespace strider
