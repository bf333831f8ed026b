#include "motion/bvh.h"

#include <cstdio>
#include <functional>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"

namespace strider {
namespace {

// A token stream over the whole file that remembers each token's line.
class Tokens {
 public:
  Tokens(std::string text, std::string file) : reader_(std::move(text), file), file_(std::move(file)) {}
  bool next(std::string_view& tok) {
    while (pos_ >= line_tokens_.size()) {
      std::string_view line;
      if (!reader_.next(line)) return false;
      line_storage_ = std::string(line);
      line_tokens_ = split_tokens(line_storage_);
      pos_ = 0;
    }
    tok = line_tokens_[pos_++];
    return true;
  }
  std::string_view expect(const char* what) {
    std::string_view t;
    if (!next(t)) fail(where(), std::string("unexpected end of file, expected ") + what);
    return t;
  }
  void expect_word(const char* word) {
    std::string_view t = expect(word);
    if (to_lower(t) != to_lower(word)) fail(where(), std::string("expected '") + word + "', found '" + std::string(t) + "'");
  }
  double number(const char* field) {
    // The token first: where() must name the line it came from (argument
    // order is unspecified; gcc and clang differed here).
    const std::string_view t = expect("a number");
    return parse_double(t, where(field));
  }
  // The remaining tokens of the current line (used for "Frame Time:" and data rows).
  std::vector<std::string_view> rest_of_line() {
    std::vector<std::string_view> out(line_tokens_.begin() + long(pos_), line_tokens_.end());
    pos_ = line_tokens_.size();
    return out;
  }
  bool next_line(std::vector<std::string_view>& toks) {
    std::string_view line;
    if (!reader_.next(line)) return false;
    line_storage_ = std::string(line);
    line_tokens_ = split_tokens(line_storage_);
    pos_ = line_tokens_.size();
    toks = line_tokens_;
    return true;
  }
  Where where(const std::string& field = "") const { return {file_, reader_.line_number(), field}; }

 private:
  LineReader reader_;
  std::string file_;
  std::string line_storage_;
  std::vector<std::string_view> line_tokens_;
  size_t pos_ = 0;
};

struct Channel {
  int joint;
  bool rotation;
  int axis;  // 0 x, 1 y, 2 z
};

void parse_joint(Tokens& in, Skeleton& s, std::vector<Channel>& channels, int parent, std::string name, int depth) {
  if (depth > 512) fail(in.where(), "hierarchy is nested too deeply");
  in.expect_word("{");
  in.expect_word("OFFSET");
  Vec3 offset;
  offset.x = in.number("OFFSET");
  offset.y = in.number("OFFSET");
  offset.z = in.number("OFFSET");
  if (s.size() >= kMaxSkeletonJoints) fail(in.where("JOINT"), "more than " + std::to_string(kMaxSkeletonJoints) + " joints");
  if (s.find(name) >= 0) fail(in.where("JOINT"), "joint name '" + name + "' appears twice");
  int j = s.add_joint(name, parent, offset);
  std::string_view t = in.expect("CHANNELS, JOINT, End Site or }");
  if (to_lower(t) == "channels") {
    long long n = parse_int(in.expect("a channel count"), in.where("CHANNELS"));
    if (n < 0 || n > 6) fail(in.where("CHANNELS"), "expected 0 to 6 channels, found " + std::to_string(n));
    for (long long i = 0; i < n; ++i) {
      std::string c = to_lower(in.expect("a channel name"));
      if (c.size() != 9 || (c.substr(1) != "position" && c.substr(1) != "rotation") || c[0] < 'x' || c[0] > 'z')
        fail(in.where("CHANNELS"), "unknown channel '" + c + "' (expected Xposition..Zrotation)");
      channels.push_back({j, c.substr(1) == "rotation", c[0] - 'x'});
    }
    t = in.expect("JOINT, End Site or }");
  }
  while (t != "}") {
    std::string key = to_lower(t);
    if (key == "joint") {
      std::string child(in.expect("a joint name"));
      parse_joint(in, s, channels, j, child, depth + 1);
    } else if (key == "end") {
      in.expect_word("Site");
      in.expect_word("{");
      in.expect_word("OFFSET");
      Vec3 e;
      e.x = in.number("End Site OFFSET");
      e.y = in.number("End Site OFFSET");
      e.z = in.number("End Site OFFSET");
      in.expect_word("}");
      s.end_sites[j] = e;
      s.has_end_site[j] = true;
    } else {
      fail(in.where(), "expected JOINT, End Site or }, found '" + std::string(t) + "'");
    }
    t = in.expect("}");
  }
}

}  // namespace

Clip read_bvh(const std::filesystem::path& path, double metres_per_unit) {
  if (metres_per_unit <= 0) metres_per_unit = 1.0;
  Tokens in(read_file(path), path.string());
  Clip clip;
  clip.source = path.string();
  clip.name = path.stem().string();
  std::vector<Channel> channels;
  in.expect_word("HIERARCHY");
  in.expect_word("ROOT");
  std::string root(in.expect("a root name"));
  parse_joint(in, clip.skeleton, channels, -1, root, 0);
  std::string_view t = in.expect("MOTION");
  if (to_lower(t) != "motion") fail(in.where(), "expected MOTION (only one ROOT is supported), found '" + std::string(t) + "'");
  in.expect_word("Frames:");
  long long frames = parse_int(in.expect("a frame count"), in.where("Frames"));
  const long long kMaxFrames = 10'000'000;
  if (frames < 1 || frames > kMaxFrames)
    fail(in.where("Frames"), "absurd frame count " + std::to_string(frames) + " (expected 1 to 10 million)");
  in.expect_word("Frame");
  in.expect_word("Time:");
  double dt = in.number("Frame Time");
  if (!(dt > 1e-5 && dt < 10)) fail(in.where("Frame Time"), "expected seconds per frame in (0.00001, 10)");
  clip.fps = 1.0 / dt;
  // Snap rates like 0.016667 s to 60 fps exactly.
  double rounded = std::round(clip.fps);
  if (std::abs(clip.fps - rounded) < 1e-2 * rounded) clip.fps = rounded;

  Skeleton& s = clip.skeleton;
  for (int j = 0; j < s.size(); ++j) {
    s.offsets[j] *= metres_per_unit;
    s.end_sites[j] *= metres_per_unit;
  }
  clip.translations.reserve(size_t(frames) * s.size());
  clip.rotations.reserve(size_t(frames) * s.size());
  std::vector<std::string_view> row;
  std::vector<double> values;
  for (long long f = 0; f < frames; ++f) {
    do {
      if (!in.next_line(row))
        fail(in.where("MOTION"),
             "file ends after " + std::to_string(f) + " of the " + std::to_string(frames) + " frames its header promises");
    } while (row.empty());
    if (row.size() != channels.size())
      fail(in.where("frame " + std::to_string(f)),
           "expected " + std::to_string(channels.size()) + " values, found " + std::to_string(row.size()));
    values.resize(row.size());
    for (size_t i = 0; i < row.size(); ++i) values[i] = parse_double(row[i], in.where("frame " + std::to_string(f)));
    int frame = clip.add_rest_frame();
    // Rotations multiply in channel order: "Zrotation Xrotation Yrotation" -> Rz·Rx·Ry.
    for (size_t i = 0; i < channels.size(); ++i) {
      const Channel& c = channels[i];
      if (c.rotation) {
        Quat& r = clip.rotation(frame, c.joint);
        r = r * axis_rotation(char('x' + c.axis), deg_to_rad(values[i]));
      } else {
        clip.translation(frame, c.joint)[c.axis] = values[i] * metres_per_unit;
      }
    }
  }
  std::vector<std::string_view> extra;
  while (in.next_line(extra))
    if (!extra.empty()) fail(in.where("MOTION"), "more frame rows than the header's Frames: " + std::to_string(frames));
  return clip;
}

void write_bvh(const std::filesystem::path& path, const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  std::ostringstream out;
  out.precision(9);
  auto indent = [&](int depth) { return std::string(size_t(depth) * 2, ' '); };
  std::vector<int> depth(s.size(), 0);
  // Depth-first: write each joint, its children, then close it.
  std::function<void(int)> write_joint = [&](int j) {
    int d = s.parents[j] < 0 ? 0 : depth[s.parents[j]] + 1;
    depth[j] = d;
    const Vec3& o = s.offsets[j];
    out << indent(d) << (s.parents[j] < 0 ? "ROOT " : "JOINT ") << s.names[j] << "\n"
        << indent(d) << "{\n"
        << indent(d + 1) << "OFFSET " << o.x << " " << o.y << " " << o.z << "\n";
    if (s.parents[j] < 0)
      out << indent(d + 1) << "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    else
      out << indent(d + 1) << "CHANNELS 3 Zrotation Xrotation Yrotation\n";
    auto kids = s.children(j);
    for (int c : kids) write_joint(c);
    if (kids.empty()) {
      Vec3 e = s.has_end_site[j] ? s.end_sites[j] : Vec3(0.0);
      out << indent(d + 1) << "End Site\n"
          << indent(d + 1) << "{\n"
          << indent(d + 2) << "OFFSET " << e.x << " " << e.y << " " << e.z << "\n"
          << indent(d + 1) << "}\n";
    }
    out << indent(d) << "}\n";
  };
  out << "HIERARCHY\n";
  write_joint(0);
  out << "MOTION\nFrames: " << clip.frames() << "\nFrame Time: " << 1.0 / clip.fps << "\n";
  char buf[64];
  for (int f = 0; f < clip.frames(); ++f) {
    std::string row;
    for (int j = 0; j < s.size(); ++j) {
      if (s.parents[j] < 0) {
        const Vec3& p = clip.translation(f, j);
        for (int k = 0; k < 3; ++k) {
          std::snprintf(buf, sizeof buf, "%.9g ", p[k]);
          row += buf;
        }
      }
      Vec3 e = quat_to_euler("ZXY", clip.rotation(f, j));
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%.9g ", rad_to_deg(e[k]));
        row += buf;
      }
    }
    row.back() = '\n';
    out << row;
  }
  write_file_atomic(path, out.str());
}

}  // namespace strider
