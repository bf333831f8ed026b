#include "tools/cli_synth.h"

#include <chrono>
#include <memory>

#include "control/script.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "motion/bvh.h"
#include "motion/motion_npz.h"
#include "motion/pose_fit.h"
#include "motion/replay_control.h"
#include "synth/model_registry.h"
#include "shot/any_motion.h"
#include "synth/control_range.h"
#include "synth/gait_phase.h"
#include "synth/synthesizer.h"
#include "tools/cli_flags.h"

namespace strider::cli {

void add_constrain_options(CLI::App* c, ConstrainOptions& o) {
  // A callback, not CLI11's negated "!--flag", which printed "{false}" in --help (issue 17).
  // `o` lives in the subcommand's arguments, which outlive parsing.
  c->add_flag_callback(
      "--no-constrain", [&o] { o.enabled = false; }, "the raw pipeline: no constrained refinement of the latent (docs/synthesis.md)");
  c->add_option("--constrain-iterations", o.iterations, "Adam steps of the constrained refinement")
      ->default_val(o.iterations)
      ->check(kNonNegative);
  c->add_option("--constrain-step", o.step, "Adam step of the constrained refinement")->default_val(o.step)->check(kPositive);
  std::string priors;
  for (const ModelKind& k : model_kinds()) {
    char w[32];
    std::snprintf(w, sizeof w, "%g", k.refinement_prior);
    priors += (priors.empty() ? "" : ", ") + k.label + " " + w;
  }
  c->add_option_function<double>(
       "--constrain-prior", [&o](double w) { o.prior = w; },
       "weight of the refined latent's mean squared offset from the mapper's; default per model (" + priors +
           ", docs/synthesis.md)")
      ->check(kNonNegative);
  std::string names;
  for (const ConstraintTermInfo& t : kConstraintTerms) names += std::string(names.empty() ? "" : ", ") + t.name;
  c->add_option_function<std::vector<std::string>>(
       "--constrain-weight",
       [&o](const std::vector<std::string>& items) {
         for (const std::string& item : items)
           if (!set_constraint_weight(o.weights, item))
             throw CLI::ValidationError("--constrain-weight", "expected TERM=WEIGHT (a number >= 0), got '" + item + "'");
       },
       "TERM=WEIGHT for a refinement cost (" + names + "; defaults in docs/synthesis.md)")
      ->type_name("TERM=W ...");
}

void add_latent_pace_options(CLI::App* c, PaceScaledSigma& o) {
  c->add_option("--latent-pace", o.walk_speed,
                "m/s above which the mapper's latent low-pass narrows with the requested speed, so runs keep their "
                "acceleration (0: the trained width everywhere; docs/synthesis.md)")
      ->default_val(o.walk_speed)
      ->check(kNonNegative);
  c->add_option("--latent-pace-min", o.min_ratio, "narrowest low-pass, as a share of the trained width")
      ->default_val(o.min_ratio)
      ->check(CLI::Range(0.05, 1.0));
}

// One line on where a replayed capture's footstep waves start (gait_phase.h),
// naming only the signals the clip has frames for.
static std::string describe_gait_phase(const GaitPhase& g) {
  char part[2][96] = {"", ""};
  if (g.walking_frames > 0) std::snprintf(part[0], sizeof part[0], "sway %.1e m/frame over %d walking frames", g.sway, g.walking_frames);
  if (g.running_frames > 0)
    std::snprintf(part[1], sizeof part[1], "facing wobble %.1e rad/frame over %d running frames", g.wobble, g.running_frames);
  const std::string signals = std::string(part[0]) + (part[0][0] && part[1][0] ? ", " : "") + part[1];
  char buf[320];
  if (g.from_control)
    std::snprintf(buf, sizeof buf, "footstep waves start at %.2f rad, where the replayed capture's gait is (%s; --no-control-phase: 0)",
                  g.phase0, signals.c_str());
  else
    std::snprintf(buf, sizeof buf, "footstep waves start at phase 0: the replayed capture's gait is too faint to read (%s)",
                  signals.empty() ? "no frames" : signals.c_str());
  return buf;
}

void add_gait_phase_option(CLI::App* c, bool& from_control) {
  c->add_flag_callback(
      "--no-control-phase", [&from_control] { from_control = false; },
      "start the footstep square waves at phase 0, not where a replayed capture's sway or facing wobble says (docs/footsteps.md)");
}

std::string describe_refinement(const Synthesis& s, const ConstrainOptions& o) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "constrained refinement, %d iterations in %.0f ms: foot skate %.2f → %.2f cm²/frame², hips off the root "
                "%.2f → %.2f cm², planted feet hovering %.2f → %.2f cm², swinging feet dragging %.2f → %.2f cm², facing %.4f → %.4f, "
                "root channels %.3f → %.3f, bones %.2f → %.2f cm²",
                o.iterations, s.refine_ms, s.before.skate, s.after.skate, s.before.hips, s.after.hips, s.before.lift, s.after.lift,
                s.before.clearance, s.after.clearance, s.before.facing, s.after.facing, s.before.root, s.after.root, s.before.bones,
                s.after.bones);
  return buf;
}

std::function<bool()> add_synth_command(CLI::App& app) {
  struct Args {
    std::string script, model = "tae", models = "models", out, data = "../shared/mocap/cmu";
    SynthesisOptions synth;
    bool raw = false, control_phase = true;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("synth", "synthesize motion from a control script (docs/synthesis.md)");
  c->add_option("SCRIPT", a->script, "control script (.toml, docs/control.md)")->required();
  std::string kinds;
  for (const std::string& k : synthesizer_kinds()) kinds += (kinds.empty() ? "" : ", ") + k + " (" + synthesizer_label(k) + ")";
  c->add_option("--model", a->model, "synthesizer: " + kinds)->default_val(a->model)->check(CLI::IsMember(synthesizer_kinds()));
  c->add_option("--models", a->models, "folder with footsteps.safetensors and the *_mapper.safetensors")->default_val(a->models);
  c->add_option("-o,--out", a->out,
                "output .npz (numpy: features, joints, contacts) or .bvh (Blender); "
                "default renders/SCRIPT_MODEL.npz");
  c->add_option("--data", a->data, "clips for the motion-matching database (--model nn)")->default_val(a->data);
  c->add_option("--hop", a->synth.hop, "frames between decoder windows")->default_val(a->synth.hop)->check(kPositive);
  c->add_option("--overlap", a->synth.overlap, "blend frames at window edges (0: hard cuts)")
      ->default_val(a->synth.overlap)
      ->check(kNonNegative);
  c->add_flag("--no-lock-feet", a->raw, "the network's raw output: no foot locking (docs/synthesis.md)");
  c->add_option("--extra-latent-sigma", a->synth.extra_latent_sigma, "ablation: more smoothing of the mapped latent (frames)")
      ->default_val(0)
      ->check(kNonNegative);
  add_constrain_options(c, a->synth.constrain);
  add_latent_pace_options(c, a->synth.latent_pace);
  add_gait_phase_option(c, a->control_phase);
  return [a, c]() {
    if (!*c) return false;
    std::filesystem::path out = a->out;
    if (out.empty()) out = std::filesystem::path("renders") / (std::filesystem::path(a->script).stem().string() + "_" + a->model + ".npz");
    std::string ext = out.extension().string();
    if (ext != ".npz" && ext != ".bvh") fail(Where{out.string(), 0, "--out"}, "expected a .npz or .bvh file name");
    ReplayLoader replay = [](const std::filesystem::path& clip, int) { return replay_control(clip); };
    ControlSignal signal = read_control_script(a->script, replay);
    SynthesizerPaths paths;
    paths.models = a->models;
    paths.data = a->data;
    paths.data_options.skeleton_for_subject["35"] = "09.asf";
    paths.data_options.read_clip = [](const std::filesystem::path& p, const LoadOptions& lo) { return load_any_motion(p, lo); };
    std::error_code ec;
    std::filesystem::path ae = std::filesystem::path(a->models) / "tae.safetensors";
    ControlRange range;
    std::string why;
    if (std::filesystem::exists(ae, ec) && trained_control_range(ae, paths.data_options, range, why, cache_directory()))
      for (const std::string& w : range_warnings(signal, range, a->script, ae.string())) log_warn(w);
    Synthesizer synth(a->model, paths);
    a->synth.lock_feet = !a->raw;
    a->synth.phase_from_control = a->control_phase && replays_capture(signal);
    auto t0 = std::chrono::steady_clock::now();
    Synthesis s = synth.synthesize(control_matrix(signal), a->synth);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    place_start(s.features, signal);
    JointMotion motion = integrate_features(s.features);
    motion.source = a->script;
    if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
    if (ext == ".npz") {
      write_motion_npz(out, motion, s.features);
    } else {
      // BVH keeps each bone's length fixed, synthesized joints do not: say how far the file is from the motion.
      Clip clip = joints_to_clip(motion);
      write_bvh(out, clip);
      FitError e = fit_error(clip, motion);
      char fit[160];
      std::snprintf(fit, sizeof fit,
                    "%s keeps fixed bone lengths: its joints are %.1f mm from the synthesized ones on average, %.1f mm at most",
                    out.filename().string().c_str(), e.mean_m * 1000, e.max_m * 1000);
      log_info(fit);
    }
    char buf[512];
    // Motion matching has no decoder: its windows are not worth a word.
    const size_t count = s.window_starts.size();
    const std::string windows = count == 0 ? "" : ", " + std::to_string(count) + (count == 1 ? " decoder window" : " decoder windows");
    std::snprintf(buf, sizeof buf, "wrote %s: %s, %d frames (%.1f s at 60 fps)%s, synthesized in %.1f ms", out.string().c_str(),
                  synth.label().c_str(), s.features.frames(), s.features.frames() / 60.0, windows.c_str(), ms);
    log_info(buf);
    if (s.refine_ms > 0) log_info(describe_refinement(s, a->synth.constrain));
    if (a->synth.phase_from_control)
      log_info(describe_gait_phase(gait_phase_from_control(control_matrix(signal), s.footsteps, a->synth.gait_phase)));
    return true;
  };
}

}  // namespace strider::cli
