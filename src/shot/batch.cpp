#include "shot/batch.h"

#include <fnmatch.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/option_label.h"
#include "core/text.h"
#include "core/toml_fields.h"
#include "shot/shot_sidecar.h"

namespace strider {
namespace {

std::vector<std::filesystem::path> expand_glob(const std::filesystem::path& pattern) {
  std::vector<std::filesystem::path> out;
  std::filesystem::path dir = pattern.parent_path().empty() ? "." : pattern.parent_path();
  const std::string name = pattern.filename().string();
  std::error_code ec;
  // FNM_PERIOD: as in a shell, "*" does not match a leading dot.
  for (auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && fnmatch(name.c_str(), e.path().filename().c_str(), FNM_PERIOD) == 0)
      out.push_back(pattern.parent_path() / e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.index, &slash, &s.count, &extra) != 3 || slash != '/' || s.count < 1 || s.index < 1 ||
      s.index > s.count)
    fail(Where{"", 0, "batch.shard"}, "expected I/N with 1 <= I <= N (e.g. 2/4), found '" + text + "'");
  return s;
}

std::vector<std::filesystem::path> manifest_shots(const std::filesystem::path& manifest, std::filesystem::path* out_root,
                                                  bool allow_outside) {
  const toml::table t = parse_toml(read_file(manifest), manifest.string());
  const TomlFields c{manifest.string(), manifest.parent_path()};
  auto resolve = [&](const std::string& p) { return c.resolve(p); };
  const std::filesystem::path folder = manifest.parent_path().empty() ? "." : manifest.parent_path();
  auto contain = [&](const std::filesystem::path& p, int line, const std::string& field) {
    if (allow_outside || path_inside(p, folder) || path_inside(p, std::filesystem::current_path())) return;
    fail(Where{manifest.string(), line, field}, "resolves to " + p.lexically_normal().string() +
                                                    ", outside the manifest's folder and the working folder (" +
                                                    option_label("batch.allow_outside") + " permits it)");
  };
  c.check_keys(t, "", {"out", "shot"});
  if (t.get("out")) {
    const std::filesystem::path out = resolve(c.text(t, "", "out", ""));
    contain(out, int(t.get("out")->source().begin.line), "out");
    if (out_root) *out_root = out;
  }
  const toml::array* shots = t.get("shot") ? t.get("shot")->as_array() : nullptr;
  if (!shots || !shots->is_array_of_tables() || shots->empty())
    fail(Where{manifest.string(), 0, "shot"}, "expected [[shot]] tables with file = \"...\" or glob = \"...\"");
  std::vector<std::filesystem::path> out;
  for (size_t i = 0; i < shots->size(); ++i) {
    const toml::table& s = *(*shots)[i].as_table();
    const int line = int(s.source().begin.line);
    const std::string where = "shot[" + std::to_string(i) + "]";
    c.check_keys(s, where, {"file", "glob"});
    auto file = s.get("file") ? std::optional<std::string>(c.text(s, where, "file", "")) : std::nullopt;
    auto glob = s.get("glob") ? std::optional<std::string>(c.text(s, where, "glob", "")) : std::nullopt;
    if (bool(file) == bool(glob)) fail(Where{manifest.string(), line, where}, "expected exactly one of file = \"...\" or glob = \"...\"");
    std::vector<std::filesystem::path> found;
    if (file) {
      found.push_back(resolve(*file));
      contain(found.back(), line, where + ".file");
      std::error_code ec;
      if (!std::filesystem::is_regular_file(found.back(), ec))
        fail(Where{manifest.string(), line, where + ".file"}, "no such shot file: " + found.back().string());
    } else {
      contain(resolve(*glob).parent_path(), line, where + ".glob");
      found = expand_glob(resolve(*glob));
      if (found.empty()) fail(Where{manifest.string(), line, where + ".glob"}, "matches no file: " + resolve(*glob).string());
      for (const std::filesystem::path& f : found) contain(f, line, where + ".glob");  // a link out of the folder
    }
    for (auto& f : found)
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  }
  return out;
}

std::vector<std::filesystem::path> shard_slice(const std::vector<std::filesystem::path>& shots, const Shard& shard) {
  std::vector<std::filesystem::path> out;
  for (size_t k = 0; k < shots.size(); ++k)
    if (int(k % size_t(shard.count)) + 1 == shard.index) out.push_back(shots[k]);
  return out;
}

BatchReport run_batch(const std::filesystem::path& manifest, const BatchOptions& o) {
  std::filesystem::path manifest_out = "renders/batch";
  const std::vector<std::filesystem::path> all = manifest_shots(manifest, &manifest_out, o.allow_outside);
  BatchReport report;
  report.out_root = o.out_root.empty() ? manifest_out : o.out_root;
  // Read every shot first (also the other shards': names must be unique
  // across the whole batch), so one run reports every bad shot file. A bad
  // one keeps its place in the order, so the shards stay the same.
  std::vector<std::optional<ShotSpec>> specs;
  std::vector<std::string> why(all.size());  // why each shot that cannot be read cannot, by position
  size_t unreadable = 0;
  std::map<std::string, std::filesystem::path> names;
  for (const auto& f : all) {
    specs.emplace_back();
    try {
      ShotSpec spec = read_shot(f, o.overrides);
      auto [it, fresh] = names.emplace(spec.name, f);
      if (!fresh)
        fail(Where{f.string(), 0, "shot.name"},
             "'" + spec.name + "' is also the name of " + it->second.string() + "; outputs would collide (set [shot] name)");
      specs.back() = std::move(spec);
    } catch (const InputError& e) {
      why[specs.size() - 1] = e.what();
      ++unreadable;
    }
  }
  if (unreadable > 0) {
    std::string msg = std::to_string(unreadable) + " of " + std::to_string(all.size()) + " shot files cannot be rendered:";
    for (auto& w : why)
      if (!w.empty()) msg += "\n  " + w;
    if (o.fail_fast) fail(msg + "\nnothing rendered (" + option_label("batch.fail_fast") + ")");
    log_warn(msg + "\nrendering the others");
  }
  std::vector<size_t> mine;
  std::vector<std::string> failures;  // this shard's unreadable shots, then those that fail to render
  for (size_t k = 0; k < all.size(); ++k)
    if (int(k % size_t(o.shard.count)) + 1 == o.shard.index) {
      if (specs[k])
        mine.push_back(k);
      else
        failures.push_back(why[k]);
    }
  report.in_other_shards = int(all.size() - mine.size());
  log_info("batch " + manifest.string() + ": " + std::to_string(all.size()) + " shots, shard " + std::to_string(o.shard.index) + "/" +
           std::to_string(o.shard.count) + " renders " + std::to_string(mine.size()) + " into " + report.out_root.string());
  ensure_directory(report.out_root);

  Progress progress("batch", int64_t(mine.size()), "shots");
  std::atomic<size_t> next{0};
  std::mutex mutex;
  const size_t in_shard = mine.size() + failures.size();
  auto worker = [&] {
    for (size_t i; (i = next++) < mine.size();) {
      const ShotSpec& spec = *specs[mine[i]];
      try {
        const std::string hash = shot_input_hash(spec, o.paths);
        if (!o.force && recorded_input_hash(report.out_root / spec.name / "shot.json") == hash) {
          std::lock_guard lock(mutex);
          ++report.skipped;
          log_info("up to date: " + spec.name);
        } else {
          RenderShotOptions ro;
          ro.out_root = report.out_root;
          ro.paths = o.paths;
          render_shot(spec, ro);
          std::lock_guard lock(mutex);
          ++report.rendered;
        }
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        failures.push_back(spec.file.string() + ": " + e.what());
        log_warn("shot failed: " + failures.back());
      }
      progress.advance();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(o.jobs, int(mine.size())); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.finish();
  report.index = write_batch_index(report.out_root);
  if (!failures.empty()) {
    // One line, as every error strider prints: each failure was also logged on its own line as it happened.
    std::string msg = std::to_string(failures.size()) + " of " + std::to_string(in_shard) + " shots failed: ";
    for (size_t i = 0; i < failures.size(); ++i) msg += (i ? "; " : "") + failures[i];
    fail(msg);
  }
  return report;
}

std::filesystem::path write_batch_index(const std::filesystem::path& root) {
  // Shards started at once each rewrite the index when their shots are done.
  // The scan and the write happen under one lock, so whichever process writes
  // last has seen every shot.json the others finished before it: the index
  // ends whole (without it, an earlier scan could be renamed into place last).
  ensure_directory(root);
  FileLock lock(root / ".index.lock");
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  // Under the lock no other process writes the index: any temporary of it is
  // a killed batch's (on any node sharing the folder).
  for (auto& e : std::filesystem::directory_iterator(root, ec))
    if (e.path().filename().string().rfind(".index.tmp-", 0) == 0) dirs.push_back(e.path());
  for (const auto& stale : dirs) std::filesystem::remove(stale, ec);
  dirs.clear();
  for (auto& e : std::filesystem::directory_iterator(root, ec))
    if (e.is_directory(ec) && std::filesystem::exists(e.path() / "shot.json", ec)) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  std::string csv = "shot,file,frames,panels,prepare_s,skin_s,scene_s,trace_s,write_s,stills_s,video_s,total_s,input_hash\n";
  std::string html =
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>strider batch</title>\n"
      "<style>body{font-family:sans-serif;background:#1c1c20;color:#ddd;margin:2em}a{color:#9cf}"
      "section{margin-bottom:2.5em}img{max-width:100%;border:1px solid #444;margin:.3em 0}"
      "td,th{padding:.2em .8em;text-align:right}</style></head><body>\n<h1>strider batch</h1>\n"
      "<p>Timings are in <a href=\"index.csv\">index.csv</a>.</p>\n";
  for (const auto& d : dirs) {
    std::ifstream in(d / "shot.json");
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) continue;
    const std::string name = d.filename().string();
    const auto& t = j["timings_s"];
    // Names and paths are CSV fields (RFC 4180): a comma or a quote in them stays in its column.
    char numbers[256];
    std::snprintf(numbers, sizeof numbers, "%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f", j.value("frames", 0), j.value("panels", 0),
                  t.value("prepare", 0.0), t.value("skin", 0.0), t.value("scene", 0.0), t.value("trace", 0.0), t.value("write", 0.0),
                  t.value("stills", 0.0), t.value("video", 0.0), t.value("total", 0.0));
    csv += csv_field(name) + "," + csv_field(j.value("file", "")) + "," + numbers + "," + j.value("input_hash", "") + "\n";
    html += "<section><h2>" + html_escape(name) + "</h2>\n<p>" + html_escape(j.value("file", "")) + " &middot; " +
            std::to_string(j.value("frames", 0)) + " frames &middot; " + std::to_string(int(t.value("total", 0.0) + 0.5)) + " s</p>\n";
    for (const auto& out : j["outputs"]) {
      const std::string o = out.get<std::string>();
      const std::string href = html_escape(name + "/" + o);
      if (o == "strip.png" || o == "sequence.png")
        html += "<a href=\"" + href + "\"><img src=\"" + href + "\" loading=\"lazy\"></a>\n";
      else if (o.size() > 4 && o.substr(o.size() - 4) == ".gif")
        html += "<img src=\"" + href + "\" loading=\"lazy\">\n";
      else
        html += "<a href=\"" + href + "\">" + html_escape(o) + "</a> ";
    }
    html += "</section>\n";
  }
  html += "</body></html>\n";
  write_file_atomic(root / "index.csv", csv);
  write_file_atomic(root / "index.html", html);
  return root / "index.html";
}

}  // namespace strider
