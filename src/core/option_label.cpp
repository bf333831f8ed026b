#include "core/option_label.h"

#include <map>
#include <mutex>

namespace strider {
namespace {

std::mutex& labels_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::string>& labels() {
  static std::map<std::string, std::string> m;
  return m;
}

}  // namespace

void set_option_label(const std::string& field, const std::string& label) {
  std::lock_guard lock(labels_mutex());
  labels()[field] = label;
}

std::string option_label(const std::string& field) {
  std::lock_guard lock(labels_mutex());
  auto it = labels().find(field);
  return it == labels().end() ? field : it->second;
}

}  // namespace strider
