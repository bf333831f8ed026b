// Helpers shared by the tests: scratch folders, small input files, and the
// location of the shared CMU data (tests that need it skip, saying so).
#pragma once
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"

namespace strider::test {

// True in the ASan + UBSan build (tools/check_sanitized.sh), where the same
// work takes 10-30x longer. A heavy test takes fewer clips, frames or shots
// there, chosen by the test itself, and goes through the same code paths; an
// assertion on a figure of the whole set (a model card's mean) holds in the
// release suite, where the test takes the whole set.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// `all` in the release build; in the sanitized one `keep` of them, evenly
// spread (the first, and every n/keep-th after it), so the part spans the
// whole: both test subjects, walks and runs.
template <class T>
std::vector<T> fewer_when_sanitized(const std::vector<T>& all, size_t keep) {
  if (!kSanitized || all.size() <= keep) return all;
  std::vector<T> part;
  for (size_t i = 0; i < keep; ++i) part.push_back(all[i * all.size() / keep]);
  return part;
}

// The message of the InputError `f` throws, or "(no error)".
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A fresh empty folder under the system temp dir, removed at exit of the test.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// Sets an environment variable (or, with nullptr, unsets it) for one scope,
// and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const char* value);
  ~ScopedEnv();
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_, old_;
  bool had_ = false;
};

// The repository's root folder (models/, scenes/, smpl/ ...).
std::filesystem::path repository_root();

// ../shared/mocap/cmu beside the checkout, or empty when it is not there.
std::filesystem::path cmu_dir();
// A folder under `dir` of links to the clips of `subjects` in cmu_dir() and
// to every skeleton, laid out as there: a test that uses some subjects only
// reads those, not the whole folder (the same loader, fewer files).
std::filesystem::path cmu_subjects_dir(const ScratchDir& dir, const std::set<std::string>& subjects);
// What an eval in the sanitized build reads: test subject 09's three clips
// (a run, a jog and the sideways walk 09_12) and, for the motion-matching
// database, seven training walks of five people instead of all 140 clips.
inline const std::set<std::string> kSanitizedEvalSubjects{"09", "01", "32", "38", "43", "55"};

// Runs the strider binary with `args` (no shell quoting needed for simple
// args); returns the exit status and puts stderr+stdout into `output`.
int run_strider(const std::string& args, std::string* output = nullptr);
// The same for any shell command line (`cd DIR && ...`, `timeout 20 ...`),
// and the binary's path to put in one.
int run_shell(const std::string& command, std::string* output = nullptr);
std::string strider_binary();

// A CSV strider wrote (no quoted fields) as rows[first column][header]: the
// numeric cells only (text columns such as a model's kind are left out).
std::map<std::string, std::map<std::string, double>> read_csv_table(const std::filesystem::path& path);

}  // namespace strider::test
