// strider command line: parses arguments (CLI11) and calls the library.
// Every user error exits with status 2 and one line naming what was wrong.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "body/amass.h"
#include "body/fit.h"
#include "compose/gltf_export.h"
#include "control/script.h"
#include "core/check.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parallel.h"
#include "core/text.h"
#include "motion/bvh.h"
#include "motion/contacts.h"
#include "motion/features.h"
#include "motion/foot_lock.h"
#include "motion/joint_arrays.h"
#include "motion/load.h"
#include "motion/motion_npz.h"
#include "motion/pose_fit.h"
#include "render/embree_scene.h"
#include "shot/any_motion.h"
#include "shot/view.h"
#include "tools/cli_body.h"
#include "tools/cli_control.h"
#include "tools/cli_flags.h"
#include "tools/cli_metrics.h"
#include "tools/cli_models.h"
#include "tools/cli_render.h"
#include "tools/cli_synth.h"

using namespace strider;

namespace {

struct MotionArgs {
  std::string clip;
  LoadOptions load;
};

void add_motion_args(CLI::App* cmd, MotionArgs& a) {
  cmd->add_option("CLIP", a.clip, "motion file: .amc (with its .asf), .bvh, strider's motion .npz, or an AMASS .npz")->required();
  add_clip_reading_options(cmd, a.load);
}

JointMotion load_any_motion(const MotionArgs& a) { return load_any_motion(a.clip, a.load); }

void parse_frames(const std::string& spec, ViewOptions& o) {
  if (spec.empty()) return;
  size_t colon = spec.find(':');
  Where w{"", 0, "--frames"};
  // Whole numbers only: "3x:5" is an error, not frames 3 to 5.
  auto frame = [&](const std::string& text, int empty) {
    if (text.empty()) return empty;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (*end || errno || v < 0 || v > 100000000) fail(w, "expected A:B (motion frames at 60 fps, whole numbers), found '" + spec + "'");
    return int(v);
  };
  if (colon == std::string::npos) {
    o.first = o.last = frame(spec, 0);
  } else {
    o.first = frame(spec.substr(0, colon), 0);
    o.last = frame(spec.substr(colon + 1), -1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  label_options_with_cli_flags();
  CLI::App app{
      "strider: control inputs to human locomotion, ray-traced with Embree.\n"
      "Motion is 60 fps, metres, Y up; see README.md and docs/."};
  app.require_subcommand(1);
  app.footer(
      "Through the launcher, tools/strider also runs:\n"
      "  tools/strider test [ctest args]   build and run the whole test suite\n"
      "  tools/strider bench ARGS          the benchmarks (strider-bench --help)");
  app.fallthrough();  // -q works before or after the subcommand
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress or info output");
  int threads = 0;
  app.add_option("--threads", threads,
                 "threads for all parallel work (default: $STRIDER_THREADS, else the CPUs this process may use: "
                 "affinity mask and cgroup quota)")
      ->check(kNonNegative);
  double max_seconds = kDefaultMaxControlSeconds;
  app.add_option("--max-seconds", max_seconds, "the longest control a script may ask for, in seconds (raise it for longer takes)")
      ->default_val(kDefaultMaxControlSeconds)
      ->check(kPositive);

  MotionArgs view_args;
  ViewOptions view;
  std::string frames_spec, size_spec = "640x360", camera = "follow";
  std::string out_dir;
  auto* view_cmd = app.add_subcommand(
      "view", "render a clip as a ray-traced skeleton (or, with --body, a fitted body), a one-subject shot: frames/, strip.png, shot.json");
  add_motion_args(view_cmd, view_args);
  view_cmd->add_option("-o,--out", out_dir, "output folder (default renders/<clip name>/)");
  view_cmd->add_option("--fps", view.fps, "rendered frames per second of motion (motion is 60 fps)")->default_val(30);
  view_cmd->add_option("--size", size_spec, "image size WIDTHxHEIGHT")->default_val("640x360");
  view_cmd->add_option("--spp", view.spp, "samples per pixel")->default_val(4)->check(CLI::Range(1, 4096));
  view_cmd->add_option("--camera", camera, "follow (damped) or fixed (frames the whole motion)")
      ->check(CLI::IsMember({"follow", "fixed"}))
      ->default_val("follow");
  view_cmd->add_option("--frames", frames_spec, "motion frame range A:B at 60 fps (inclusive; A: or :B open)");
  view_cmd->add_option("--strip", view.strip_frames, "frames in strip.png (0: none)")->default_val(8)->check(CLI::Range(0, 64));
  bool strip_only = false;
  view_cmd->add_flag("--strip-only", strip_only, "write strip.png only, no per-frame PNGs");
  std::string body_file;
  bool no_lock = false, with_body = false;
  // A flag and a separate file option: an optional value after --body would
  // swallow the CLIP that follows it ("view --body 16_15.amc").
  view_cmd->add_flag("--body", with_body, "render a fitted body instead of the skeleton");
  view_cmd->add_option("--body-file", body_file, "the body .npz for --body (implies --body)")->default_str("smpl/strider_neutral.npz");
  view_cmd->add_flag("--no-lock-feet", no_lock, "with --body: fit the joints as they are, without foot locking");

  MotionArgs feat_args;
  std::string feat_out;
  auto* feat_cmd = app.add_subcommand("features", "export the 73-value features, world joints and contacts as .npz");
  add_motion_args(feat_cmd, feat_args);
  feat_cmd->add_option("-o,--out", feat_out, "output .npz")->required()->check(output_extension({".npz"}));

  MotionArgs conv_args;
  std::string conv_out;
  std::string conv_layout = "cmu21";
  double conv_fps = 0;
  auto* conv_cmd = app.add_subcommand(
      "convert", "write a clip as a 21-joint CMU-style BVH (metres, 60 fps) or as joint positions in a research layout (.npy)");
  add_motion_args(conv_cmd, conv_args);
  conv_cmd->add_option("-o,--out", conv_out, "output .bvh, or .npy: a (T, J, 3) float32 array of joint positions (metres, Y up)")
      ->check(output_extension({".bvh", ".npy"}))
      ->required();
  conv_cmd->add_option("--write-layout", conv_layout, "joint layout of a .npy output: cmu21, smpl22 (HumanML3D order), smpl24, h36m17, h36m32")
      ->default_val(conv_layout)
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (const JointLayout& l : joint_layouts()) names.push_back(l.name);
        return names;
      }()));
  conv_cmd->add_option("--write-fps", conv_fps, "frame rate of a .npy output (default: the layout's: cmu21 60, smpl22 20, smpl24 30, h36m17/h36m32 50)")
      ->check(kPositive);

  MotionArgs export_args;
  std::string export_out, export_body = default_body_path().string();
  bool export_raw = false;
  auto* export_cmd = app.add_subcommand("export", "fit a body to a clip or motion and write a skinned, animated glTF (.glb) or its SMPL parameters as AMASS lays them out (.npz)");
  add_motion_args(export_cmd, export_args);
  export_cmd
      ->add_option("-o,--out", export_out,
                   "output .glb (Blender: File > Import > glTF 2.0) or .npz (AMASS layout: poses (N, 3J: 72 for strider's body, 156 for SMPL+H), trans, betas, mocap_framerate; Z up)")
      ->check(output_extension({".glb", ".npz"}))
      ->required();
  export_cmd->add_option("--body", export_body, "body .npz: strider's, or your SMPL, SMPL+H or SMPL-X model (an AMASS file keeps its shape on its own family's body)")->default_val(export_body);
  export_cmd->add_flag("--no-lock-feet", export_raw, "fit the joints as they are, without foot locking");

  auto run_model_command = cli::add_model_commands(app, argc, argv);
  auto run_control_command = cli::add_control_command(app);
  auto run_synth_command = cli::add_synth_command(app);
  auto run_body_command = cli::add_body_commands(app);
  auto run_render_command = cli::add_render_commands(app);
  auto run_metrics_command = cli::add_metrics_command(app);

  // An unknown command is named (CLI11 would only say that one is required).
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--threads" || arg == "--max-seconds") {
      ++i;
      continue;
    }
    if (arg.empty() || arg[0] == '-') continue;
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->check_name(arg);
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "strider: error: unknown command '%s' (commands: %s; tools/strider --help)\n", printable(arg, 60).c_str(),
                   names.c_str());
      return 2;
    }
    break;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  set_quiet(quiet);
  try {
    set_thread_count(threads);  // also checks STRIDER_THREADS
    set_max_control_seconds(max_seconds);
    if (run_model_command() || run_control_command() || run_synth_command() || run_body_command() || run_render_command() ||
        run_metrics_command()) {
    } else if (*view_cmd) {
      parse_frames(frames_spec, view);
      parse_image_size(size_spec, {"", 0, "--size"}, view.width, view.height);
      view.camera = camera == "fixed" ? CameraMode::Fixed : CameraMode::Follow;
      view.out_dir = out_dir;
      view.write_frames = !strip_only;
      if (with_body || !body_file.empty()) view.body = body_file.empty() ? default_body_path() : std::filesystem::path(body_file);
      view.array_fps = view_args.load.array_fps;
      view.lock_feet = !no_lock;
      JointMotion m = load_any_motion(view_args);
      ViewResult r = render_view(m, view);
      if (r.posed_from_parameters) {
        log_info("body posed from the file's SMPL parameters (no fit)");
      } else if (!view.body.empty()) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "body fitted to the joints: mean error %.1f mm, max %.1f mm", r.fit_mean_m * 1000,
                      r.fit_max_m * 1000);
        log_info(buf);
      }
      log_info("wrote " + std::to_string(r.frames_written) + " frames and " + r.strip.string() + " in " +
               std::to_string(r.seconds).substr(0, 5) + " s (Embree ISA " + embree_isa() + ")");
    } else if (*export_cmd) {
      BodyModel body = read_body_npz(export_body);
      JointMotion m;
      BodyFit fit;
      const bool own_pose = is_amass_npz(export_args.clip);
      if (own_pose) {
        // SMPL parameters keep their own pose (and shape, on their own body): no refit.
        AmassMotion a = read_amass(export_args.clip, body, export_args.load.array_fps);
        m = amass_joints(body, a, std::filesystem::path(export_args.clip).stem().string());
        fit.betas = amass_betas_for(body, a);
        fit.poses = std::move(a.poses);
      } else {
        m = load_any_motion(export_args);
        if (!export_raw) lock_feet(m, detect_contacts(m));
        fit = fit_body(body, m);
      }
      char how[160];
      if (own_pose)
        std::snprintf(how, sizeof how, "posed from the file's SMPL parameters (%s body, %s)", body.layout().name.c_str(),
                      fit.betas == std::vector<double>(fit.betas.size(), 0.0) ? "mean shape" : "the file's shape");
      else
        std::snprintf(how, sizeof how, "fit error mean %.1f mm, max %.1f mm; planted soles put on the floor (moved at most %.1f mm)",
                      fit.mean_error_m * 1000, fit.max_error_m * 1000, fit.floor_shift_max_m * 1000);
      char buf[512];
      if (to_lower(std::filesystem::path(export_out).extension().string()) == ".npz") {
        write_amass(export_out, body, fit.poses, fit.betas, m.fps);
        std::snprintf(buf, sizeof buf, "wrote %s: SMPL parameters in AMASS's layout, (%zu, %d) poses at %g fps, Z up; %s", export_out.c_str(),
                      fit.poses.size(), 3 * body.joints(), m.fps, how);
        log_info(buf);
        return 0;
      }
      GltfExportInfo info = write_body_glb(export_out, body, fit, m.fps, m.name.empty() ? "strider" : m.name);
      std::snprintf(buf, sizeof buf, "wrote %s: %d vertices, %d joints, %d frames (%.1f s); %s", export_out.c_str(), info.vertices,
                    info.joints, info.frames, info.seconds, how);
      log_info(buf);
    } else if (*feat_cmd) {
      JointMotion m = load_any_motion(feat_args);
      Features f = compute_features(m);
      write_motion_npz(feat_out, m, f);
      log_info("wrote " + feat_out + ": " + std::to_string(f.frames()) + " frames x 73 features at 60 fps");
    } else if (*conv_cmd && to_lower(std::filesystem::path(conv_out).extension().string()) == ".npy") {
      JointMotion m = load_any_motion(conv_args);
      const JointLayout& layout = *find_joint_layout(conv_layout);
      write_joint_array(conv_out, m, layout, conv_fps);
      log_info("wrote " + conv_out + ": " + layout.name + " joint positions (T, " + std::to_string(layout.joints) + ", 3) at " +
               format_number(conv_fps > 0 ? conv_fps : layout.fps, "%g") + " fps, metres, Y up");
    } else if (*conv_cmd) {
      JointMotion m = load_any_motion(conv_args);
      Clip clip = joints_to_clip(m);
      write_bvh(conv_out, clip);
      FitError e = fit_error(clip, m);
      char buf[160];
      std::snprintf(buf, sizeof buf, "wrote %s: %d frames, joint error mean %.2f mm, max %.2f mm (bone-length variation)", conv_out.c_str(),
                    clip.frames(), e.mean_m * 1000, e.max_m * 1000);
      log_info(buf);
    }
  } catch (const InputError& e) {
    // From the parts, not what(): a NUL byte quoted from a file would cut what() short.
    std::fprintf(stderr, "strider: error: %s\n", printable(format_where(e.where(), e.message())).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "strider: error: out of memory: the input asks for more than this machine has\n");
    return 2;
  } catch (const InternalError& e) {
    std::fprintf(stderr, "strider: internal error (a bug in strider, please report it): %s\n", printable(e.what()).c_str());
    return 3;
  } catch (const std::exception& e) {
    // Not classified where it was thrown: a bug in strider, reported as one.
    std::fprintf(stderr, "strider: internal error (a bug in strider, please report it): %s\n", printable(e.what()).c_str());
    return 3;
  }
  return 0;
}
