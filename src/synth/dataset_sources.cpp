#include "synth/dataset_sources.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "core/files.h"
#include "core/toml_fields.h"
#include "synth/dataset.h"

namespace strider {

namespace {

// A name is a prefix in "SOURCE:GROUP" and in model cards: no ':' and no spaces.
bool plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '-' || c == '_' || c == '.'; });
}

std::set<std::string> groups(const TomlFields& f, const toml::table& t, const std::string& part, const char* name) {
  std::set<std::string> out;
  const toml::node* n = t.get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) f.error(*n, f.key(part, name), "expected an array of group names, e.g. [\"13\", \"49\"]");
  for (const toml::node& e : *a) {
    auto s = e.value_exact<std::string>();
    if (!s || s->empty()) f.error(e, f.key(part, name), "expected a group name (a string)");
    out.insert(*s);
  }
  return out;
}

}  // namespace

bool is_dataset_description(const std::filesystem::path& path) { return path.extension() == ".toml"; }

DatasetDescription read_dataset_description(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(Where{file.string()}, "no such dataset description");
  const toml::table t = parse_toml(read_file(file), file.string());
  TomlFields f{file.string(), file.parent_path()};
  f.check_keys(t, "", {"source"});
  const toml::node* list = t.get("source");
  if (!list || !list->as_array() || list->as_array()->empty())
    fail(Where{file.string(), 0, "source"}, "expected one or more [[source]] tables (name, folder, group_field, validation, test)");
  DatasetDescription d;
  d.file = file;
  int i = 0;
  for (const toml::node& node : *list->as_array()) {
    const std::string part = "source[" + std::to_string(i++) + "]";
    const toml::table* s = node.as_table();
    if (!s) f.error(node, part, "expected a table");
    f.check_keys(*s, part, {"name", "folder", "group_field", "content_field", "validation", "test", "skeleton_for"});
    DataSource src;
    src.line = f.line(node);
    src.name = f.text(*s, part, "name", "");
    if (!plain_name(src.name))
      fail(Where{file.string(), src.line, part + ".name"}, "expected a name of letters, digits, '-', '_' or '.', found '" + src.name + "'");
    for (const DataSource& other : d.sources)
      if (other.name == src.name) fail(Where{file.string(), src.line, part + ".name"}, "'" + src.name + "' names two sources");
    const std::string folder = f.text(*s, part, "folder", "");
    if (folder.empty()) fail(Where{file.string(), src.line, part + ".folder"}, "expected the folder of this source's clips");
    src.folder = f.resolve(folder).lexically_normal();
    if (!std::filesystem::is_directory(src.folder, ec))
      f.error(*s->get("folder"), part + ".folder", "no such folder: " + src.folder.string());
    src.group_field = f.integer(*s, part, "group_field", 0, 0, 16);
    src.content_field = f.integer(*s, part, "content_field", -1, -1, 16);
    src.validation = groups(f, *s, part, "validation");
    src.test = groups(f, *s, part, "test");
    for (const std::string& g : src.validation)
      if (src.test.count(g)) f.error(*s->get("test"), part + ".test", "'" + g + "' is in both validation and test");
    if (const toml::node* sk = s->get("skeleton_for")) {
      const toml::table* m = sk->as_table();
      if (!m) f.error(*sk, part + ".skeleton_for", "expected a table of SUBJECT = \"FILE.asf\"");
      for (const auto& [k, v] : *m) {
        auto asf = v.value_exact<std::string>();
        if (!asf) f.error(v, part + ".skeleton_for." + std::string(k.str()), "expected the name of an .asf file");
        src.skeleton_for[std::string(k.str())] = *asf;
      }
    }
    d.sources.push_back(std::move(src));
  }
  return d;
}

Split split_of(const DatasetDescription& d) {
  Split split;
  split.validation.clear();
  split.test.clear();
  for (const DataSource& s : d.sources) {
    for (const std::string& g : s.validation) split.validation.insert(s.name + ":" + g);
    for (const std::string& g : s.test) split.test.insert(s.name + ":" + g);
  }
  return split;
}

std::string name_field(const std::filesystem::path& path, int index) {
  const std::string stem = path.stem().string();
  size_t begin = 0;
  for (int k = 0; k < index; ++k) {
    begin = stem.find('_', begin);
    if (begin == std::string::npos) return "";
    ++begin;
  }
  return stem.substr(begin, stem.find('_', begin) - begin);
}

std::filesystem::path dataset_root(const std::filesystem::path& data) {
  return is_dataset_description(data) ? data.parent_path() : data;
}

}  // namespace strider
