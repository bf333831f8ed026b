#include "synth/dataset.h"

#include <algorithm>
#include <exception>
#include <optional>

#include "core/error.h"
#include "core/log.h"
#include "core/parallel.h"
#include "motion/load.h"
#include "synth/dataset_sources.h"

namespace strider {

std::string subject_of(const std::filesystem::path& path) {
  std::string stem = path.stem().string();
  return stem.substr(0, stem.find('_'));
}

std::string Split::role(const std::string& subject) const {
  if (test.count(subject)) return "test";
  if (validation.count(subject)) return "validation";
  return "train";
}

namespace {

std::vector<DatasetClip> load_folder(const std::filesystem::path& dir, const DatasetOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) fail(Where{dir.string()}, "expected a folder of motion clips");
  std::vector<std::filesystem::path> paths;
  for (auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".amc" || ext == ".bvh" || ext == ".npz" || ext == ".npy") paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) fail(Where{dir.string()}, "no .amc, .bvh, .npz or .npy clips found");
  // Clips load in parallel, one task each; what each task logged, its clip
  // and its error are kept in its slot and taken in path order, so the clips,
  // the messages and the error that stops a strict load are those of a
  // serial load whatever the thread count.
  struct Slot {
    std::optional<DatasetClip> clip;
    std::string log;
    std::exception_ptr error;
  };
  std::vector<Slot> slots(paths.size());
  Progress progress("reading clips", int64_t(paths.size()), "clips");
  parallel_for(long(paths.size()), 1, [&](long begin, long end) {
    for (long i = begin; i < end; ++i) {
      const std::filesystem::path& p = paths[size_t(i)];
      Slot& slot = slots[size_t(i)];
      LogCapture capture;
      LoadOptions lo;
      std::string subject = subject_of(p);
      auto sk = options.skeleton_for_subject.find(subject);
      std::error_code ec;
      bool own_asf = std::filesystem::exists(p.parent_path() / (subject + ".asf"), ec);
      if (sk != options.skeleton_for_subject.end() && p.extension() == ".amc" && !own_asf) {
        std::filesystem::path asf = sk->second;
        lo.skeleton = (asf.is_absolute() ? asf : p.parent_path() / asf).string();
      }
      try {
        JointMotion m = options.read_clip ? options.read_clip(p, lo) : load_motion(p, lo);
        slot.clip = DatasetClip{p.stem().string(), subject, p, compute_features(m)};
      } catch (...) {
        slot.error = std::current_exception();
      }
      slot.log = capture.take();
      progress.advance();
    }
  });
  std::vector<DatasetClip> clips;
  for (Slot& slot : slots) {
    log_held(slot.log);
    if (slot.clip) {
      clips.push_back(std::move(*slot.clip));
      continue;
    }
    try {
      std::rethrow_exception(slot.error);
    } catch (const InputError& e) {
      if (!options.skip_unreadable) throw;
      log_warn(std::string("skipping: ") + e.what());
    }
  }
  progress.finish();
  if (clips.empty()) fail(Where{dir.string()}, "none of the " + std::to_string(paths.size()) + " clips could be read");
  return clips;
}

}  // namespace

std::vector<DatasetClip> load_clips(const std::filesystem::path& data, const DatasetOptions& options) {
  if (!is_dataset_description(data)) return load_folder(data, options);
  const DatasetDescription d = read_dataset_description(data);
  std::vector<DatasetClip> clips;
  for (const DataSource& src : d.sources) {
    DatasetOptions o = options;
    for (const auto& [subject, asf] : src.skeleton_for) o.skeleton_for_subject[subject] = asf;
    log_info("source " + src.name + ": " + src.folder.string());
    for (DatasetClip& c : load_folder(src.folder, o)) {
      const std::string group = name_field(c.path, src.group_field);
      if (group.empty())
        fail(Where{c.path.string()}, "its name has no field " + std::to_string(src.group_field) + " (group_field of source '" + src.name +
                                         "', " + data.string() + ":" + std::to_string(src.line) + ")");
      c.source = src.name;
      c.subject = src.name + ":" + group;
      if (src.content_field >= 0) c.content = name_field(c.path, src.content_field);
      clips.push_back(std::move(c));
    }
  }
  return clips;
}

WindowSet make_windows(const std::vector<DatasetClip>& clips, const std::vector<int>& which, int length, int stride,
                       int min_frames) {
  WindowSet w;
  w.length = length;
  for (int c : which) {
    int n = clips[size_t(c)].features.frames();
    if (n < min_frames) continue;
    for (int s = 0;; s += stride) {
      w.clip.push_back(c);
      w.start.push_back(s);
      w.valid.push_back(std::min(length, n - s));
      if (s + length >= n) break;
    }
  }
  w.data.resize(Eigen::Index(w.count()) * length, kFeatures);
  for (int i = 0; i < w.count(); ++i) {
    const Features& f = clips[size_t(w.clip[size_t(i)])].features;
    for (int t = 0; t < length; ++t) {
      int src = std::min(w.start[size_t(i)] + t, f.frames() - 1);
      for (int k = 0; k < kFeatures; ++k) w.data(Eigen::Index(i) * length + t, k) = float(f.row(src)[k]);
    }
  }
  return w;
}

void mirror_features(MatrixF& rows) {
  MatrixF src = rows;
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (int j = 0; j < kJoints; ++j) {
      int m = kMirror[size_t(j)];
      rows(r, 3 + 3 * j) = -src(r, 3 + 3 * m);
      rows(r, 4 + 3 * j) = src(r, 4 + 3 * m);
      rows(r, 5 + 3 * j) = src(r, 5 + 3 * m);
    }
    rows(r, kFeatVelX) = -src(r, kFeatVelX);
    rows(r, kFeatYaw) = -src(r, kFeatYaw);
    rows(r, kFeatContacts + 0) = src(r, kFeatContacts + 2);
    rows(r, kFeatContacts + 1) = src(r, kFeatContacts + 3);
    rows(r, kFeatContacts + 2) = src(r, kFeatContacts + 0);
    rows(r, kFeatContacts + 3) = src(r, kFeatContacts + 1);
  }
}

void Normalization::fit(const MatrixF& rows) {
  const Eigen::Index channels = rows.cols();
  mean.assign(size_t(channels), 0.f);
  std.assign(size_t(channels), 1.f);
  for (Eigen::Index k = 0; k < channels; ++k) {
    double m = rows.col(k).cast<double>().mean();
    double var = (rows.col(k).cast<double>().array() - m).square().mean();
    mean[size_t(k)] = float(m);
    std[size_t(k)] = var > 1e-8 ? float(std::sqrt(var)) : 1.f;
  }
}

void Normalization::apply(MatrixF& rows) const {
  for (Eigen::Index k = 0; k < rows.cols(); ++k) rows.col(k) = (rows.col(k).array() - mean[size_t(k)]) / std[size_t(k)];
}

void Normalization::invert(MatrixF& rows) const {
  for (Eigen::Index k = 0; k < rows.cols(); ++k) rows.col(k) = rows.col(k).array() * std[size_t(k)] + mean[size_t(k)];
}

void gather_windows(const MatrixF& src, int length, const std::vector<int>& order, size_t first, int count, MatrixF& batch) {
  batch.resize(Eigen::Index(count) * length, src.cols());
  for (int i = 0; i < count; ++i)
    batch.middleRows(Eigen::Index(i) * length, length) = src.middleRows(Eigen::Index(order[first + size_t(i)]) * length, length);
}

}  // namespace strider
