#include "core/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace strider {

bool path_inside(const fs::path& p, const fs::path& root) {
  std::error_code ec;
  // An empty path is the working folder (the parent_path() of a bare name).
  const fs::path a = fs::weakly_canonical(fs::absolute(p.empty() ? fs::path(".") : p, ec), ec);
  const fs::path r = fs::weakly_canonical(fs::absolute(root, ec), ec);
  auto [rend, aend] = std::mismatch(r.begin(), r.end(), a.begin(), a.end());
  return rend == r.end() || (std::next(rend) == r.end() && rend->empty());  // "dir/" ends in an empty part
}

void require_regular_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::regular) return;
  if (st.type() == fs::file_type::not_found || ec) fail({path.string()}, "no such file");
  const char* what = st.type() == fs::file_type::directory   ? "a folder"
                     : st.type() == fs::file_type::fifo      ? "a FIFO (named pipe)"
                     : st.type() == fs::file_type::character ? "a character device"
                     : st.type() == fs::file_type::block     ? "a block device"
                     : st.type() == fs::file_type::socket    ? "a socket"
                                                             : "not a regular file";
  fail({path.string()}, std::string("is ") + what + ", expected a regular file");
}

std::string read_file(const fs::path& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail({path.string()}, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp_path_for(const fs::path& target) {
  static std::atomic<int> counter{0};
  fs::path dir = target.parent_path();
  std::string name =
      "." + target.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + target.extension().string();
  return dir / name;
}

int remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    // ".name.tmp-PID-N.ext", maybe with a writer's own suffix (ffmpeg's ".log").
    const std::string name = it->path().filename().string();
    const size_t at = name.find(".tmp-");
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + at + 5, nullptr, 10);
    if (pid > 0 && (kill(pid_t(pid), 0) == 0 || errno != ESRCH)) continue;  // alive (or not ours to judge)
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
  return int(stale.size());
}

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) ensure_directory(target_.parent_path());
  temp_ = temp_path_for(target_);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) fail({target_.string()}, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

FileLock::FileLock(const fs::path& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(Where{path.string()}, std::string("cannot open the lock file: ") + std::strerror(errno));
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const int e = errno;
    ::close(fd_);
    fail(Where{path.string()}, std::string("cannot lock: ") + std::strerror(e));
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp(), std::ios::binary);
    if (!f) fail({path.string()}, std::string("cannot write: ") + std::strerror(errno));
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) fail({path.string()}, "write failed (disk full?)");
  }
  out.commit();
}

void ensure_directory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) fail({dir.string()}, "cannot create folder: " + ec.message());
}

fs::path cache_directory() {
  if (const char* own = std::getenv("STRIDER_CACHE")) {
    const std::string v = own;
    return v.empty() || v == "off" ? fs::path() : fs::path(v);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "strider";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "strider";
  return {};
}

}  // namespace strider
