#include "core/error.h"

#include "core/option_label.h"

namespace strider {

std::string format_where(const Where& where, const std::string& message) {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    out += ": ";
  }
  if (!where.field.empty()) out += where.field + ": ";
  return out + message;
}

void fail(const Where& where, const std::string& message) {
  Where named = where;
  named.field = option_label(where.field);
  throw InputError(named, message);
}

void fail(const std::string& message) { throw InputError(message); }

}  // namespace strider
