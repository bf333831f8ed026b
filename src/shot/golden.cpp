#include "shot/golden.h"

#include <algorithm>
#include <cmath>

#include "compose/compare.h"
#include "compose/exr_aovs.h"
#include "core/error.h"
#include "core/files.h"
#include "core/text.h"
#include "core/log.h"

namespace strider {
namespace {

Picture picture_of(const std::filesystem::path& p) {
  return p.extension() == ".exr" ? aov_mosaic(p) : read_picture(p);
}

std::string flat(const std::string& rel) {
  std::string s = rel;
  std::replace(s.begin(), s.end(), '/', '_');
  return std::filesystem::path(s).replace_extension(".png").string();
}

}  // namespace

Picture aov_mosaic(const std::filesystem::path& path) {
  ExrChannels e = read_exr_channels(path);
  const int w = e.width, h = e.height;
  Picture out(5 * w, h);
  Image beauty(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) beauty.at(x, y)[c] = e.at(x, y, std::string(1, "RGB"[c]));
  paste(out, to_picture(beauty), 0, 0);
  auto byte = [](float v) { return uint8_t(std::lround(255 * std::clamp(v, 0.0f, 1.0f))); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float z = e.at(x, y, "Z");
      uint8_t d = byte(z >= AovImage::kSkyDepth ? 0.0f : std::exp(-z / 5.0f));
      const uint32_t id = uint32_t(e.at(x, y, "id"));
      const uint8_t id_rgb[3] = {uint8_t((id * 97) & 255), uint8_t((id * 57) & 255), uint8_t((id * 151) & 255)};
      for (int c = 0; c < 3; ++c) {
        out.at(w + x, y)[c] = d;
        out.at(2 * w + x, y)[c] = byte(0.5f + 0.5f * e.at(x, y, std::string("N.") + "XYZ"[c]));
        out.at(3 * w + x, y)[c] = byte(e.at(x, y, std::string("albedo.") + "RGB"[c]));
        out.at(4 * w + x, y)[c] = id_rgb[c];
      }
    }
  return out;
}

std::vector<std::string> golden_files(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const char* still : {"strip.png", "sequence.png"})
    if (std::filesystem::exists(dir / still)) out.push_back(still);
  std::vector<std::string> frames;
  if (std::filesystem::is_directory(dir / "frames"))
    for (auto& e : std::filesystem::directory_iterator(dir / "frames")) frames.push_back(e.path().filename().string());
  std::sort(frames.begin(), frames.end());
  std::vector<std::string> picked;
  if (!frames.empty())
    for (size_t i : {size_t(0), frames.size() / 2, frames.size() - 1})
      if (std::find(picked.begin(), picked.end(), frames[i]) == picked.end()) picked.push_back(frames[i]);
  for (const std::string& f : picked) out.push_back("frames/" + f);
  if (std::filesystem::is_directory(dir / "exr")) {
    std::vector<std::string> panels;
    for (auto& e : std::filesystem::directory_iterator(dir / "exr")) panels.push_back(e.path().filename().string());
    std::sort(panels.begin(), panels.end());
    for (const std::string& p : panels)
      for (const std::string& f : picked) {
        std::string exr = "exr/" + p + "/" + std::filesystem::path(f).replace_extension(".exr").string();
        if (std::filesystem::exists(dir / exr)) out.push_back(exr);
      }
  }
  return out;
}

GoldenReport run_golden(const std::vector<std::filesystem::path>& shots, const GoldenOptions& o) {
  if (o.goldens.empty()) fail(Where{"", 0, "golden.goldens"}, "expected the folder of golden images");
  GoldenReport report;
  const std::filesystem::path renders = o.report / "renders";
  std::string rows;
  for (const auto& file : shots) {
    ShotSpec spec = read_shot(file, o.overrides);
    RenderShotOptions ro;
    ro.out_root = renders;
    ro.paths = o.paths;
    ShotResult r = render_shot(spec, ro);
    for (const std::string& rel : golden_files(r.dir)) {
      GoldenFile g{spec.name, rel};
      const std::filesystem::path golden = o.goldens / spec.name / rel, actual = r.dir / rel;
      if (o.update) {
        ensure_directory(golden.parent_path());
        write_file_atomic(golden, read_file(actual));
        g.passed = true;
        ++report.updated;
        report.files.push_back(g);
        continue;
      }
      std::error_code ec;
      g.missing = !std::filesystem::exists(golden, ec);
      CompareResult c;
      if (!g.missing) {
        c = compare_pictures(picture_of(golden), picture_of(actual), o.pixel_threshold, o.max_failing_share,
                             o.max_mean_difference);
        g.passed = c.same_size && c.passed;
        g.max_difference = c.max_difference;
        g.failing_share = c.same_size ? c.failing_share : 1.0;
        g.mean_difference = c.same_size ? c.mean_difference : 255.0;
      }
      if (!g.passed) {
        ++report.failed;
        const std::string base = spec.name + "_" + flat(rel);
        const std::filesystem::path img = o.report / "images";
        ensure_directory(img);
        write_picture(img / ("actual_" + base), picture_of(actual));
        std::string cells = "<td><img src=\"images/actual_" + html_escape(base) + "\"></td>";
        if (!g.missing) {
          write_picture(img / ("expected_" + base), picture_of(golden));
          cells = "<td><img src=\"images/expected_" + html_escape(base) + "\"></td>" + cells;
          if (c.same_size) {
            write_picture(img / ("diff_" + base), c.diff);
            cells += "<td><img src=\"images/diff_" + html_escape(base) + "\"></td>";
          }
        }
        char stats[200];
        std::snprintf(stats, sizeof stats, "%s: %.3f %% of pixels over %d (max difference %d, mean difference %.2f)",
                      g.missing ? "no golden" : (c.same_size ? "differs" : "size differs"), 100 * g.failing_share,
                      o.pixel_threshold, g.max_difference, g.mean_difference);
        rows += "<tr><th>" + html_escape(spec.name + "/" + rel) + "<br><small>" + stats + "</small></th>" + cells + "</tr>\n";
        log_warn("golden " + spec.name + "/" + rel + ": " + stats);
      }
      report.files.push_back(g);
    }
  }
  ensure_directory(o.report);
  double largest_mean = 0;
  for (const GoldenFile& g : report.files)
    if (!g.missing) largest_mean = std::max(largest_mean, g.mean_difference);
  char summary[300];
  std::snprintf(summary, sizeof summary,
                "%zu files, %d failed, %d updated; a pixel fails above %d/255, a file above %.2f %% of its pixels or a mean "
                "difference above %.2f/255 (the largest here: %.3f)",
                report.files.size(), report.failed, report.updated, o.pixel_threshold, 100 * o.max_failing_share,
                o.max_mean_difference, largest_mean);
  report.index = o.report / "index.html";
  write_file_atomic(report.index,
                    "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>strider goldens</title><style>"
                    "body{font-family:sans-serif;background:#1c1c20;color:#ddd}img{image-rendering:pixelated;"
                    "min-width:192px;border:1px solid #444}th{text-align:left;padding-right:1em}</style></head><body>\n"
                    "<h1>strider golden images</h1>\n<p>" + std::string(summary) + "</p>\n" +
                        (rows.empty() ? std::string("<p>Every file matches.</p>\n")
                                      : "<table><tr><th>file</th><th>expected</th><th>actual</th><th>diff (failing pixels red)</th></tr>\n" +
                                            rows + "</table>\n") +
                        "</body></html>\n");
  return report;
}

}  // namespace strider
