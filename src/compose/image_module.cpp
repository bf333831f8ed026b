#include "compose/image_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "core/error.h"

namespace strider {

std::vector<std::string> image_module_candidates() {
  std::vector<std::string> paths;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path() / STRIDER_IMAGE_MODULE_NAME).string());
  paths.push_back(STRIDER_IMAGE_MODULE_PATH);
  return paths;
}

namespace {

const ImageModule* load_image_module() {
  std::string tried;
  for (const std::string& path : image_module_candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += " " + path;
      continue;
    }
    // RTLD_LOCAL: OpenImageIO's symbols stay the module's own.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) fail({path}, std::string("cannot load strider's image module: ") + dlerror());
    auto entry = reinterpret_cast<const ImageModule* (*)()>(dlsym(handle, "strider_image_module"));
    if (!entry) fail({path}, "not strider's image module: it has no strider_image_module()");
    const ImageModule* m = entry();
    if (!m || m->abi != kImageModuleAbi)
      fail({path}, "strider's image module was built for another version of strider (table " + std::to_string(m ? m->abi : 0) +
                       ", expected " + std::to_string(kImageModuleAbi) + "): rebuild it with the strider target");
    return m;
  }
  fail("strider's image module " STRIDER_IMAGE_MODULE_NAME " (OpenImageIO) is not installed: looked for" + tried +
       "; build it with the strider target");
}

}  // namespace

const ImageModule& image_module() {
  // A failed load throws and is tried again by the next call.
  static std::mutex mutex;
  static const ImageModule* module = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (!module) module = load_image_module();
  return *module;
}

}  // namespace strider
