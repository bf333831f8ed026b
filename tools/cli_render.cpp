#include "tools/cli_render.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/error.h"
#include "core/log.h"
#include "core/text.h"
#include "render/embree_scene.h"
#include "shot/batch.h"
#include "shot/golden.h"
#include "shot/shot_render.h"
#include "tools/cli_flags.h"

namespace strider::cli {
namespace {

struct OverrideArgs {
  std::string quality, size;
  ShotOverrides ov;
  std::string models, data;
};

void add_override_options(CLI::App* c, OverrideArgs& a) {
  c->add_option("--quality", a.quality, "preview (640x360 per panel, 2 spp) or final (1280x720, 16 spp); default: the shot's")
      ->check(CLI::IsMember({"preview", "final"}));
  c->add_option("--size", a.size, "panel size WIDTHxHEIGHT, overrides the preset");
  c->add_option("--spp", a.ov.spp, "camera samples per pixel, overrides the preset")->check(CLI::Range(1, 4096));
  c->add_option("--fps", a.ov.fps, "rendered frames per second (the motion is 60 fps)")->check(CLI::Range(1.0, 60.0));
  // kPositive's message printed the whole range up to DBL_MAX (issue 17).
  const CLI::Validator positive_seconds(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == 0 && std::isfinite(v) && v > 0 ? "" : "expected a number of seconds > 0, found " + text;
      },
      "SECONDS > 0");
  c->add_option("--seconds", a.ov.seconds, "render only the first SECONDS of each shot (quick looks, tests)")->check(positive_seconds);
  c->add_option("--models", a.models, "folder with the shipped weights (default: models/)");
  c->add_option("--data", a.data, "CMU clips for the motion-matching baseline (default: ../shared/mocap/cmu)");
}

ShotOverrides overrides_of(OverrideArgs& a) {
  ShotOverrides ov = a.ov;
  ov.quality = a.quality;
  if (!a.size.empty()) parse_image_size(a.size, {"", 0, "--size"}, ov.width, ov.height);
  return ov;
}

ShotPaths paths_of(const OverrideArgs& a) {
  ShotPaths p = default_shot_paths();
  if (!a.models.empty()) p.models = a.models;
  if (!a.data.empty()) p.data = a.data;
  return p;
}

}  // namespace

std::function<bool()> add_render_commands(CLI::App& app) {
  struct RenderArgs {
    std::string shot, out = "renders";
    OverrideArgs o;
  };
  auto r = std::make_shared<RenderArgs>();
  auto* rc = app.add_subcommand("render", "render a shot file: comparison frames, strip, sequence still, video (docs/shots.md)");
  rc->add_option("SHOT", r->shot, "shot file (.toml); every control script is one too")->required()->check(CLI::ExistingFile);
  rc->add_option("-o,--out", r->out, "output root: the shot goes to OUT/NAME/")->default_val(r->out);
  add_override_options(rc, r->o);

  struct BatchArgs {
    std::string manifest, out, shard;
    int jobs = 1;
    bool force = false, fail_fast = false, allow_outside = false;
    OverrideArgs o;
  };
  auto b = std::make_shared<BatchArgs>();
  auto* bc = app.add_subcommand("batch", "render a manifest's shots, skipping up-to-date ones; --shard for clusters (docs/shots.md)");
  bc->add_option("MANIFEST", b->manifest, "batch manifest (.toml): [[shot]] file = ... or glob = ...")
      ->required()
      ->check(CLI::ExistingFile);
  bc->add_option("-o,--out", b->out, "output root (default: the manifest's `out`, else renders/batch)");
  bc->add_option("--shard", b->shard,
                 "I/N: render the I-th of N deterministic slices (1-based), e.g. "
                 "$((SLURM_ARRAY_TASK_ID+1))/N or $((JOB_COMPLETION_INDEX+1))/N");
  bc->add_option("--jobs", b->jobs, "shots rendered at once (they share the one thread pool and the loaded synthesizers)")
      ->default_val(1)
      ->check(CLI::Range(1, 64));
  bc->add_flag("--force", b->force, "render even the shots whose outputs are up to date");
  bc->add_flag("--fail-fast", b->fail_fast, "render nothing when a shot file cannot be read (default: report it, render the others)");
  bc->add_flag("--allow-outside", b->allow_outside, "let the manifest's out, file and glob paths leave its folder and the working folder");
  add_override_options(bc, b->o);

  struct GoldenArgs {
    std::vector<std::string> shots;
    std::string goldens, report = "renders/golden";
    bool update = false;
    GoldenOptions g;
    OverrideArgs o;
  };
  auto g = std::make_shared<GoldenArgs>();
  auto* gc = app.add_subcommand("golden",
                                "golden-image tests of shots (your models too): render, compare with stored images, "
                                "report diffs (docs/shots.md)");
  gc->add_option("SHOTS", g->shots, "shot files to render and compare")->required()->check(CLI::ExistingFile);
  gc->add_option("--goldens", g->goldens, "folder of golden images: GOLDENS/SHOT_NAME/...")->required();
  gc->add_option("--report", g->report, "renders, diffs and index.html go here")->default_val(g->report);
  gc->add_flag("--update-goldens", g->update, "write the goldens from this render (also: STRIDER_UPDATE_GOLDENS=1)");
  gc->add_option("--threshold", g->g.pixel_threshold, "a pixel fails when a channel differs by more (0-255)")
      ->default_val(g->g.pixel_threshold)
      ->check(CLI::Range(0, 255));
  gc->add_option("--fail-share", g->g.max_failing_share, "a file fails when more than this share of pixels fail")
      ->default_val(g->g.max_failing_share)
      ->check(CLI::Range(0.0, 1.0));
  gc->add_option("--max-mean", g->g.max_mean_difference,
                 "a file fails when its mean channel difference is larger (0-255): a shading change no pixel's threshold catches")
      ->default_val(g->g.max_mean_difference)
      ->check(CLI::Range(0.0, 255.0));
  add_override_options(gc, g->o);

  return [r, rc, b, bc, g, gc]() {
    if (*gc) {
      GoldenOptions opts = g->g;
      opts.goldens = g->goldens;
      opts.report = g->report;
      const char* env = std::getenv("STRIDER_UPDATE_GOLDENS");
      opts.update = g->update || (env && std::string(env) == "1");
      opts.overrides = overrides_of(g->o);
      opts.paths = paths_of(g->o);
      std::vector<std::filesystem::path> shots(g->shots.begin(), g->shots.end());
      GoldenReport rep = run_golden(shots, opts);
      if (opts.update) {
        log_info("updated " + std::to_string(rep.updated) + " goldens in " + g->goldens);
        return true;
      }
      const std::string summary = std::to_string(rep.files.size() - size_t(rep.failed)) + " of " + std::to_string(rep.files.size()) +
                                  " golden images match; report " + rep.index.string();
      if (rep.failed > 0) fail(summary);
      log_info(summary);
      return true;
    }
    if (*rc) {
      ShotSpec shot = read_shot(r->shot, overrides_of(r->o));
      RenderShotOptions opts;
      opts.out_root = r->out;
      opts.paths = paths_of(r->o);
      ShotResult res = render_shot(shot, opts);
      char buf[320];
      std::snprintf(buf, sizeof buf, "wrote %s/: %d frames x %d panels in %.1f s (prepare %.1f s, trace %.1f s, video %.1f s; Embree %s)",
                    res.dir.string().c_str(), res.frames, res.panels, res.timings.total, res.timings.prepare, res.timings.trace,
                    res.timings.video, embree_isa().c_str());
      log_info(buf);
      return true;
    }
    if (*bc) {
      BatchOptions opts;
      opts.overrides = overrides_of(b->o);
      opts.paths = paths_of(b->o);
      opts.out_root = b->out;
      opts.jobs = b->jobs;
      opts.force = b->force;
      opts.fail_fast = b->fail_fast;
      opts.allow_outside = b->allow_outside;
      opts.shard = parse_shard(b->shard);
      BatchReport rep = run_batch(b->manifest, opts);
      log_info("batch: " + std::to_string(rep.rendered) + " rendered, " + std::to_string(rep.skipped) + " up to date, " +
               std::to_string(rep.in_other_shards) + " in other shards; index " + rep.index.string());
      return true;
    }
    return false;
  };
}

}  // namespace strider::cli
