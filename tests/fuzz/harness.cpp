#include "harness.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "core/log.h"

namespace strider::fuzz {
namespace {
struct Scratch {
  std::filesystem::path path;
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    path = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("strider-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    set_quiet(true);  // readers' info lines ("dropped a bind-pose frame") would flood the log
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

const std::filesystem::path& scratch_dir() {
  static Scratch scratch;
  return scratch.path;
}

std::filesystem::path write_input(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

std::filesystem::path write_text(const std::string& text, const std::string& name) {
  return write_input(reinterpret_cast<const uint8_t*>(text.data()), text.size(), name);
}

}  // namespace strider::fuzz
