// File helpers: whole-file reads with clear errors, and atomic writes
// (write to a temporary name beside the target, then rename into place), so
// no output is ever left half written.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace strider {

namespace fs = std::filesystem;

// Reads a whole file; fails with "PATH: cannot open ..." when missing.
// Fails naming the file unless it is a regular file (or a link to one): a
// folder, a FIFO (which would block), a device (/dev/zero never ends) or a
// socket is refused by name, before anything opens it.
void require_regular_file(const fs::path& path);
std::string read_file(const fs::path& path);  // after require_regular_file

// `p` lies in `root` or below it, both made absolute with symbolic links
// resolved (what does not exist yet is taken as written).
bool path_inside(const fs::path& p, const fs::path& root);

// A temporary path beside `target` that keeps its extension (image writers
// choose the format by extension): "dir/.name.tmp-PID-N.ext".
fs::path temp_path_for(const fs::path& target);

// Removes, anywhere under `dir`, the temporaries of temp_path_for() whose
// writing process has died (a killed run's leftovers); those of a live
// process stay. Returns how many went.
int remove_stale_temporaries(const fs::path& dir);

// Owns a temporary file until commit() renames it onto the target. If the
// object dies uncommitted (an exception), the temporary is removed.
class AtomicOutput {
 public:
  explicit AtomicOutput(fs::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  const fs::path& temp() const { return temp_; }
  const fs::path& target() const { return target_; }
  void commit();

 private:
  fs::path target_, temp_;
  bool committed_ = false;
};

// An exclusive advisory lock (flock) on `path`, created if missing, held for
// the object's life: another process locking the same path waits. For a
// read-then-write that must see every other process's finished work (the
// batch index that several shards rewrite). Fails naming the path.
class FileLock {
 public:
  explicit FileLock(const fs::path& path);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

// Creates parent folders, writes `bytes` atomically.
void write_file_atomic(const fs::path& path, std::string_view bytes);

// Creates the folder (and parents) or fails naming it.
void ensure_directory(const fs::path& dir);

// Where strider keeps what it can always recompute (docs/reliability.md,
// "The cache"): $STRIDER_CACHE, else $XDG_CACHE_HOME/strider, else
// $HOME/.cache/strider (the XDG base directory rule). Empty, meaning no
// cache, when STRIDER_CACHE is set to "" or "off", or no home is known; a
// relative XDG_CACHE_HOME is ignored, as the rule says.
fs::path cache_directory();

}  // namespace strider
