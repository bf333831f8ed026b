#include "core/check.h"

namespace strider {

void check_failed(const char* file, int line, const char* condition, const std::string& message) {
  // __FILE__ is the compiler's path; from src/ (tests/, tools/) on it reads the same on every machine.
  std::string path = file;
  for (const char* root : {"/src/", "/tests/", "/tools/"}) {
    const size_t at = path.rfind(root);
    if (at != std::string::npos) {
      path = path.substr(at + 1);
      break;
    }
  }
  throw InternalError(path + ":" + std::to_string(line) + ": check failed: " + condition + (message.empty() ? "" : ": " + message));
}

}  // namespace strider
