// The metrics tables of `strider metrics` and of a shot's `[output] metrics`
// (docs/bring-your-own.md): one row per motion, eval's metrics
// (synth/clip_metrics.h) as Markdown, CSV and JSON. A row without a truth
// leaves the error columns empty ("–" in Markdown, absent in JSON).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "synth/clip_metrics.h"

namespace strider {

struct MetricsRow {
  std::string name, path;
  ClipMetrics metrics;
};

// `with_truth`: the error columns are shown at all.
std::string metrics_markdown(const std::vector<MetricsRow>& rows, bool with_truth);
std::string metrics_csv(const std::vector<MetricsRow>& rows);
nlohmann::json metrics_json(const std::vector<MetricsRow>& rows, const std::string& truth, const std::string& align);

// DIR/metrics.md, metrics.csv and metrics.json, atomically; returns their names.
std::vector<std::filesystem::path> write_metrics_tables(const std::filesystem::path& dir, const std::vector<MetricsRow>& rows,
                                                        const std::string& truth, const std::string& align);

}  // namespace strider
