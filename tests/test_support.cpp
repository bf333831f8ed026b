#include "test_support.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "synth/dataset.h"

namespace strider::test {

namespace {
// The suite, and every strider it runs, keeps nothing in the user's cache
// folder (core/files.h cache_directory): a test that wants a cache names
// its own scratch folder.
const bool g_cache_off = [] { return setenv("STRIDER_CACHE", "off", 1) == 0; }();
}  // namespace

ScopedEnv::ScopedEnv(std::string name, const char* value) : name_(std::move(name)) {
  if (const char* old = std::getenv(name_.c_str())) {
    had_ = true;
    old_ = old;
  }
  value ? setenv(name_.c_str(), value, 1) : unsetenv(name_.c_str());
}
ScopedEnv::~ScopedEnv() { had_ ? setenv(name_.c_str(), old_.c_str(), 1) : unsetenv(name_.c_str()); }

ScratchDir::ScratchDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("strider-test-" + std::to_string(getpid()) + "-" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path ScratchDir::write(const std::string& name, const std::string& text) const {
  std::filesystem::path p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::filesystem::path repository_root() { return std::filesystem::path(STRIDER_TEST_DIR) / ".."; }

std::filesystem::path cmu_dir() {
  std::filesystem::path p = std::filesystem::path(STRIDER_TEST_DIR) / ".." / ".." / "shared" / "mocap" / "cmu";
  std::error_code ec;
  if (std::filesystem::is_directory(p / "asfamc", ec)) return std::filesystem::weakly_canonical(p);
  return {};
}

std::filesystem::path cmu_subjects_dir(const ScratchDir& dir, const std::set<std::string>& subjects) {
  const std::filesystem::path from = cmu_dir(), to = dir / "cmu";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(from)) {
    if (!entry.is_regular_file() || (entry.path().extension() != ".asf" && !subjects.count(subject_of(entry.path())))) continue;
    const std::filesystem::path link = to / std::filesystem::relative(entry.path(), from);
    std::filesystem::create_directories(link.parent_path());
    std::filesystem::create_symlink(entry.path(), link);
  }
  return to;
}

int run_strider(const std::string& args, std::string* output) { return run_shell(std::string(STRIDER_BINARY) + " " + args, output); }

std::string strider_binary() { return STRIDER_BINARY; }

int run_shell(const std::string& command, std::string* output) {
  std::string cmd = command + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf;
  std::string out;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  int status = pclose(pipe);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::map<std::string, std::map<std::string, double>> read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
  std::map<std::string, std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string key;
    std::getline(r, key, ',');
    for (size_t c = 1; c < header.size() && std::getline(r, cell, ','); ++c) {
      char* end = nullptr;
      if (cell.empty()) continue;
      const double v = std::strtod(cell.c_str(), &end);
      if (*end == 0) rows[key][header[c]] = v;
    }
  }
  return rows;
}

}  // namespace strider::test
