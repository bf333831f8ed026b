#include "motion/asf_amc.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/option_label.h"
#include "core/text.h"

namespace strider {
namespace {

// Acclaim rotation: angles applied in the listed order, first axis first:
// "XYZ" with (a,b,c) -> Rz(c)·Ry(b)·Rx(a).
Quat acclaim_rotation(std::string_view order, const Vec3& radians) {
  Quat q(1, 0, 0, 0);
  for (size_t i = 0; i < order.size(); ++i) q = axis_rotation(order[i], radians[int(i)]) * q;
  return q;
}

std::string upper(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = char(std::toupper((unsigned char)c));
  return o;
}

// An Acclaim axis order: three letters, each of X, Y and Z (a longer one
// would be read past its three angles).
std::string axis_order(std::string_view token, const Where& where) {
  std::string o = upper(token);
  const bool ok = o.size() == 3 && o.find_first_not_of("XYZ") == std::string::npos && o[0] != o[1] && o[1] != o[2] && o[0] != o[2];
  if (!ok) fail(where, "expected an axis order of X, Y and Z (such as XYZ), found '" + std::string(token) + "'");
  return o;
}

Vec3 parse_vec3(const std::vector<std::string_view>& t, size_t first, const Where& w) {
  if (t.size() < first + 3) fail(w, "expected three numbers");
  return {parse_double(t[first], w), parse_double(t[first + 1], w), parse_double(t[first + 2], w)};
}

// Parses one "begin ... end" bone block; `line` is the "begin" line already read.
AsfBone parse_bone(LineReader& in, bool degrees) {
  AsfBone b;
  std::string_view line;
  bool in_limits = false;
  int begin_line = in.line_number();
  while (in.next(line)) {
    auto t = split_tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    std::string key = to_lower(t[0]);
    if (key == "end") {
      if (b.name.empty()) fail(in.where("name"), "bone block has no name");
      if (b.limits.size() != 0 && b.limits.size() != b.dofs.size())
        fail(in.where("limits"),
             "bone '" + b.name + "' has " + std::to_string(b.limits.size()) + " limits for " + std::to_string(b.dofs.size()) + " DOFs");
      return b;
    }
    if (in_limits && key[0] == '(') {
      // continuation line "(min max)"
    } else {
      in_limits = false;
    }
    if (key == "id") continue;
    if (key == "name") {
      if (t.size() < 2) fail(in.where("name"), "expected a bone name");
      b.name = std::string(t[1]);
    } else if (key == "direction") {
      b.direction = parse_vec3(t, 1, in.where("direction"));
      double len = glm::length(b.direction);
      if (len > 1e-12) b.direction /= len;
    } else if (key == "length") {
      if (t.size() < 2) fail(in.where("length"), "expected a number");
      b.length = parse_double(t[1], in.where("length"));
      if (b.length < 0) fail(in.where("length"), "bone length must not be negative");
      // 10^6 units is kilometres in any unit a skeleton uses: a typo, not a bone.
      if (b.length > 1e6) fail(in.where("length"), "absurd bone length " + format_number(b.length, "%g") + " (expected at most 10^6 units)");
    } else if (key == "axis") {
      Vec3 a = parse_vec3(t, 1, in.where("axis"));
      b.axis = degrees ? Vec3(deg_to_rad(a.x), deg_to_rad(a.y), deg_to_rad(a.z)) : a;
      if (t.size() >= 5) b.axis_order = axis_order(t[4], in.where("axis"));
    } else if (key == "dof") {
      for (size_t i = 1; i < t.size(); ++i) {
        std::string d = to_lower(t[i]);
        if (d == "tx" || d == "ty" || d == "tz" || d == "l")
          fail(in.where("dof"), "bone '" + b.name + "': translation/length DOF '" + d + "' is not supported (only rx, ry, rz)");
        if (d != "rx" && d != "ry" && d != "rz") fail(in.where("dof"), "unknown DOF '" + d + "', expected rx, ry or rz");
        b.dofs.push_back(d);
      }
    } else if (key == "limits" || key[0] == '(') {
      in_limits = true;
      std::string joined;
      for (size_t i = (key == "limits" ? 1 : 0); i < t.size(); ++i) joined += std::string(t[i]) + " ";
      for (char& c : joined)
        if (c == '(' || c == ')') c = ' ';
      auto nums = split_tokens(joined);
      for (size_t i = 0; i + 1 < nums.size(); i += 2) {
        auto parse_limit = [&](std::string_view s) {
          std::string l = to_lower(s);
          if (l == "inf" || l == "-inf") return l[0] == '-' ? -1e30 : 1e30;
          return parse_double(s, in.where("limits"));
        };
        b.limits.push_back({parse_limit(nums[i]), parse_limit(nums[i + 1])});
      }
    } else if (key == "bodymass" || key == "cofmass") {
      continue;
    } else {
      fail(in.where(std::string(t[0])),
           "unknown bone field (expected id, name, direction, "
           "length, axis, dof, limits, end)");
    }
  }
  fail({in.file(), begin_line, "begin"}, "bone block is not closed by 'end'");
}

}  // namespace

AsfSkeleton read_asf(const std::filesystem::path& path) {
  AsfSkeleton asf;
  asf.file = path.string();
  LineReader in(read_file(path), path.string());
  std::string_view line;
  std::string section;
  std::map<std::string, std::string> parent_of;
  std::map<std::string, int> hierarchy_line;  // where each child was given its parent
  std::vector<AsfBone> bones;
  bool saw_root = false, saw_bonedata = false;
  while (in.next(line)) {
    auto t = split_tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    if (t[0][0] == ':') {
      section = to_lower(t[0]);
      if (section == ":root") saw_root = true;
      if (section == ":bonedata") saw_bonedata = true;
      if (section == ":units" && t.size() >= 3) section = ":units";  // inline form is rare
      continue;
    }
    std::string key = to_lower(t[0]);
    if (section == ":units") {
      if (key == "length" && t.size() >= 2) {
        asf.length_unit = parse_double(t[1], in.where("units length"));
        if (!(asf.length_unit >= 1e-4 && asf.length_unit <= 1e4))
          fail(in.where("units length"), "expected a scale in [1e-4, 1e4] (CMU: 0.45), found " + format_number(asf.length_unit, "%g"));
      } else if (key == "angle" && t.size() >= 2) {
        std::string a = to_lower(t[1]);
        if (a != "deg" && a != "rad") fail(in.where("units angle"), "expected deg or rad, found '" + a + "'");
        asf.degrees = a == "deg";
      }
    } else if (section == ":root") {
      if (key == "order") {
        for (size_t i = 1; i < t.size(); ++i) {
          const std::string ch = upper(t[i]);
          const bool known = ch.size() == 2 && (ch[0] == 'T' || ch[0] == 'R') && ch[1] >= 'X' && ch[1] <= 'Z';
          if (!known) fail(in.where("root order"), "unknown channel '" + ch + "' (expected TX, TY, TZ, RX, RY, RZ)");
          if (std::find(asf.root_order.begin(), asf.root_order.end(), ch) != asf.root_order.end())
            fail(in.where("root order"), "channel '" + ch + "' appears twice");
          asf.root_order.push_back(ch);
        }
      } else if (key == "axis" && t.size() >= 2) {
        asf.root_axis_order = axis_order(t[1], in.where("root axis"));
      } else if (key == "position") {
        asf.root_position = parse_vec3(t, 1, in.where("root position"));
      } else if (key == "orientation") {
        Vec3 o = parse_vec3(t, 1, in.where("root orientation"));
        asf.root_orientation = asf.degrees ? Vec3(deg_to_rad(o.x), deg_to_rad(o.y), deg_to_rad(o.z)) : o;
      }
    } else if (section == ":bonedata") {
      if (key == "begin" && bones.size() >= size_t(kMaxSkeletonJoints))
        fail(in.where(), "more than " + std::to_string(kMaxSkeletonJoints) + " bones");
      if (key == "begin")
        bones.push_back(parse_bone(in, asf.degrees));
      else
        fail(in.where(), "expected 'begin' of a bone block, found '" + std::string(t[0]) + "'");
    } else if (section == ":hierarchy") {
      if (key == "begin" || key == "end") continue;
      for (size_t i = 1; i < t.size(); ++i) {
        std::string child(t[i]);
        if (parent_of.count(child)) fail(in.where("hierarchy"), "bone '" + child + "' has two parents");
        if (child == "root" || child == t[0]) fail(in.where("hierarchy"), "bone '" + child + "' cannot be a child here");
        parent_of[child] = std::string(t[0]);
        hierarchy_line[child] = in.line_number();
      }
    }
  }
  if (!saw_root) fail({asf.file}, "not an ASF skeleton: no ':root' section");
  if (!saw_bonedata || bones.empty()) fail({asf.file}, "not an ASF skeleton: no ':bonedata' bones");
  if (asf.root_order.empty()) asf.root_order = {"TX", "TY", "TZ", "RX", "RY", "RZ"};
  std::set<std::string> names = {"root"};
  for (const AsfBone& b : bones) names.insert(b.name);
  for (const auto& [child, parent] : parent_of)
    for (const std::string& name : {child, parent})
      if (!names.count(name)) fail({asf.file, hierarchy_line[child], "hierarchy"}, "bone '" + name + "' is not in :bonedata");
  // Order bones parents-first so the clip's joints satisfy parents[j] < j
  // (a round per level of the tree: quadratic at worst, in at most 4,096 bones).
  std::set<std::string> placed = {"root"};
  std::vector<bool> used(bones.size(), false);
  for (size_t round = 0; round < bones.size(); ++round) {
    bool progress = false;
    for (size_t i = 0; i < bones.size(); ++i) {
      if (used[i]) continue;
      auto it = parent_of.find(bones[i].name);
      if (it == parent_of.end()) fail({asf.file, 0, ":hierarchy"}, "bone '" + bones[i].name + "' is not in the hierarchy");
      if (!placed.count(it->second)) continue;
      bones[i].parent = it->second;
      asf.bones.push_back(bones[i]);
      placed.insert(bones[i].name);
      used[i] = true;
      progress = true;
    }
    if (!progress) break;
  }
  if (asf.bones.size() != bones.size()) fail({asf.file, 0, ":hierarchy"}, "some bones are not connected to the root");
  // In metres, no bone of a human body is longer than 2 m (a femur is about
  // half a metre); longer ones come from a wrong ":units length" or a broken
  // file, and would make a body of absurd size without an error.
  for (const AsfBone& b : asf.bones)
    if (b.length * asf.metres_per_unit() > 2.0)
      fail({asf.file, 0, "bone " + b.name + ".length"},
           "is " + format_number(b.length * asf.metres_per_unit(), "%g") + " m with \":units length " + format_number(asf.length_unit, "%g") +
               "\" (0.0254 / length metres per unit); expected a human bone of at most 2 m");
  return asf;
}

Clip read_amc(const std::filesystem::path& path, const AsfSkeleton& asf, double fps) {
  if (!(fps > 0 && fps < 10000)) fail({path.string(), 0, "fps"}, "frame rate must be in (0, 10000)");
  Clip clip;
  clip.source = path.string();
  clip.name = path.stem().string();
  clip.fps = fps;
  const double m = asf.metres_per_unit();
  // Joint 0 is the root; joint b+1 is bone b, placed at its start.
  Skeleton& s = clip.skeleton;
  s.add_joint("root", -1, Vec3(0.0));
  std::map<std::string, int> joint_of = {{"root", 0}};
  for (const AsfBone& b : asf.bones) {
    int parent = joint_of.at(b.parent);
    Vec3 offset(0.0);
    if (parent > 0) {
      const AsfBone& pb = asf.bones[size_t(parent - 1)];
      offset = pb.direction * pb.length * m;
    }
    joint_of[b.name] = s.add_joint(b.name, parent, offset);
  }
  for (size_t i = 0; i < asf.bones.size(); ++i) {
    int j = int(i) + 1;
    if (s.children(j).empty()) {
      s.has_end_site[j] = true;
      s.end_sites[j] = asf.bones[i].direction * asf.bones[i].length * m;
    }
  }
  std::vector<Quat> C(s.size()), Cinv(s.size());
  C[0] = acclaim_rotation(asf.root_axis_order, asf.root_orientation);
  for (size_t i = 0; i < asf.bones.size(); ++i) C[i + 1] = acclaim_rotation(asf.bones[i].axis_order, asf.bones[i].axis);
  for (int j = 0; j < s.size(); ++j) Cinv[j] = glm::inverse(C[j]);

  LineReader in(read_file(path), path.string());
  std::string_view line;
  bool degrees = asf.degrees;
  int frame = -1, expected_index = 0;
  std::vector<bool> seen;
  auto check_frame_complete = [&](const Where& w) {
    if (frame < 0) return;
    for (size_t i = 0; i < asf.bones.size(); ++i)
      if (!asf.bones[i].dofs.empty() && !seen[i + 1])
        fail(w, "frame " + std::to_string(expected_index) + " lacks bone '" + asf.bones[i].name + "'");
    if (!seen[0]) fail(w, "frame " + std::to_string(expected_index) + " lacks the root");
  };
  const size_t kMaxFrames = 10'000'000;
  while (in.next(line)) {
    auto t = split_tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    if (t[0][0] == ':') {
      std::string h = to_lower(t[0]);
      if (h == ":degrees")
        degrees = true;
      else if (h == ":radians")
        degrees = false;
      continue;
    }
    if (t.size() == 1 && std::isdigit((unsigned char)t[0][0])) {
      long long idx = parse_int(t[0], in.where("frame number"));
      check_frame_complete(in.where());
      if (frame >= 0) ++expected_index;
      if (frame < 0)
        expected_index = int(idx);
      else if (idx != expected_index)
        fail(in.where("frame number"), "expected frame " + std::to_string(expected_index) + ", found " + std::to_string(idx));
      if (size_t(clip.frames()) >= kMaxFrames) fail(in.where(), "absurd frame count (over 10 million)");
      frame = clip.add_rest_frame();
      seen.assign(s.size(), false);
      continue;
    }
    if (frame < 0) fail(in.where(), "expected a frame number before bone values");
    std::string name(t[0]);
    auto it = joint_of.find(name);
    if (it == joint_of.end()) fail(in.where(name), "bone is not in the skeleton " + asf.file);
    int j = it->second;
    if (seen[j]) fail(in.where(name), "bone appears twice in one frame");
    seen[j] = true;
    std::vector<double> v;
    for (size_t i = 1; i < t.size(); ++i) v.push_back(parse_double(t[i], in.where(name)));
    // 10^5 degrees is hundreds of turns: no capture writes that, a corrupt file does.
    const double max_angle = degrees ? 1e5 : deg_to_rad(1e5);
    auto angle = [&](double a) {
      if (std::abs(a) > max_angle) fail(in.where(name), "absurd angle " + format_number(a, "%g") + (degrees ? " (expected at most 10^5 degrees)" : " (expected at most 1745 radians)"));
      return degrees ? deg_to_rad(a) : a;
    };
    if (j == 0) {
      if (v.size() != asf.root_order.size())
        fail(in.where("root"), "expected " + std::to_string(asf.root_order.size()) + " values, found " + std::to_string(v.size()));
      Vec3 pos = asf.root_position, rot(0.0);
      std::string rot_order;
      for (size_t k = 0; k < v.size(); ++k) {
        const std::string& ch = asf.root_order[k];
        int axis = ch[1] - 'X';
        if (axis < 0 || axis > 2) fail({asf.file, 0, "root order"}, "unknown channel '" + ch + "'");
        if (ch[0] == 'T')
          pos[axis] = v[k] + asf.root_position[axis];
        else {
          rot[int(rot_order.size())] = angle(v[k]);
          rot_order += ch[1];
        }
      }
      clip.translation(frame, 0) = pos * m;
      clip.rotation(frame, 0) = C[0] * acclaim_rotation(rot_order, rot) * Cinv[0];
    } else {
      const AsfBone& b = asf.bones[size_t(j - 1)];
      if (v.size() != b.dofs.size())
        fail(in.where(name), "expected " + std::to_string(b.dofs.size()) + " values, found " + std::to_string(v.size()));
      Vec3 rot(0.0);
      std::string order;
      for (size_t k = 0; k < v.size(); ++k) {
        rot[int(k)] = angle(v[k]);
        order += char(std::toupper((unsigned char)b.dofs[k][1]));
      }
      clip.rotation(frame, j) = C[j] * acclaim_rotation(order, rot) * Cinv[j];
    }
  }
  check_frame_complete(in.where());
  if (clip.frames() == 0) fail({path.string()}, "no frames: not an AMC motion file?");
  return clip;
}

std::filesystem::path asf_for_amc(const std::filesystem::path& amc) {
  std::string stem = amc.stem().string();
  std::string subject = stem.substr(0, stem.find('_'));
  std::filesystem::path asf = amc.parent_path() / (subject + ".asf");
  std::error_code ec;
  if (std::filesystem::exists(asf, ec)) return asf;
  std::string msg = "no skeleton file " + asf.string() + " for this motion; pass one with " + option_label("motion.skeleton") + " FILE.asf";
  if (subject == "35")
    msg += " (subject 35 has no ASF in the shared CMU set; its bone set matches 09.asf, so " + option_label("motion.skeleton") + " " +
           (amc.parent_path() / "09.asf").string() + " works with other bone lengths)";
  fail({amc.string()}, msg);
}

}  // namespace strider
