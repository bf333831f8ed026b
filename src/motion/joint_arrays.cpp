#include "motion/joint_arrays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/check.h"
#include "core/error.h"
#include "motion/clip_checks.h"
#include "core/files.h"
#include "core/log.h"
#include "core/npz.h"
#include "core/pickle.h"
#include "core/option_label.h"
#include "core/text.h"

namespace strider {

namespace {

struct MdmSample {
  std::string text;   // its prompt
  size_t frames = 0;  // its valid frames (0: all)
};

// MDM's results.npy: a 0-d object array holding a dict of 'motion' (N, J, 3,
// T), 'text' (N prompts) and 'lengths' (N valid frame counts), read through
// the restricted unpickler (core/pickle.h), which never runs code.
NpyArray mdm_motion(const NpyArray& objects, const std::string& file, int sample, MdmSample& out) {
  const Pickle pickle = read_pickle(objects.bytes, file);
  PyRef root = pickle.root;
  if (root->kind == PyValue::Kind::Array && root->items.size() == 1) root = root->items[0];
  if (root->kind != PyValue::Kind::Dict)
    fail(Where{file}, "a NumPy object array that is not a dict; strider reads MDM's results.npy ({'motion', 'text', 'lengths'})");
  const PyRef motion = root->get("motion");
  if (!motion || motion->kind != PyValue::Kind::Array || motion->array.dtype == "|O")
    fail(Where{file, 0, "motion"}, "expected a numeric array of joint positions (MDM: (N, 22, 3, T))");
  const size_t s = size_t(std::max(sample, 0));
  if (const PyRef text = root->get("text"); text && text->kind == PyValue::Kind::List && s < text->items.size() &&
                                             text->items[s]->kind == PyValue::Kind::Str)
    out.text = text->items[s]->text;
  if (const PyRef lengths = root->get("lengths"); lengths && lengths->kind == PyValue::Kind::Array) {
    const std::vector<double> n = lengths->array.to_doubles(file + ": lengths");
    if (s < n.size()) {
      if (!(n[s] >= 0 && n[s] <= 1e7)) fail(Where{file, 0, "lengths"}, "expected frame counts");
      out.frames = size_t(n[s]);
    }
  }
  return motion->array;
}

}  // namespace

JointMotion read_joint_array(const std::filesystem::path& path, const JointArrayOptions& o) {
  const std::string file = path.string();
  const std::string bytes = read_file(path);
  NpyArray a = decode_npy(std::vector<uint8_t>(bytes.begin(), bytes.end()), file);
  MdmSample mdm;
  if (a.dtype == "|O") a = mdm_motion(a, file, o.sample, mdm);
  const std::vector<size_t>& s = a.shape;
  // Element (t, j, k) is at t·ts + j·js + k·ks (after the sample's offset).
  size_t frames = 0, joints = 0, ts = 0, js = 0, ks = 0, offset = 0, samples = 1;
  std::string layout_of_shape;
  if (s.size() == 3 && s[2] == 3) {
    frames = s[0], joints = s[1], ts = s[1] * 3, js = 3, ks = 1, layout_of_shape = "(T, J, 3)";
  } else if (s.size() == 3 && s[1] == 3) {
    joints = s[0], frames = s[2], js = 3 * s[2], ks = s[2], ts = 1, layout_of_shape = "(J, 3, T)";
  } else if (s.size() == 4 && (s[3] == 3 || s[2] == 3)) {
    samples = s[0];
    if (o.sample < 0 || size_t(o.sample) >= samples)
      fail(Where{file, 0, "load.sample"}, "sample " + std::to_string(o.sample) + " of a batch of " + std::to_string(samples) +
                                              " (expected 0 to " + std::to_string(samples - 1) + ")");
    if (s[3] == 3)
      frames = s[1], joints = s[2], ts = s[2] * 3, js = 3, ks = 1, layout_of_shape = "(N, T, J, 3)";
    else
      joints = s[1], frames = s[3], js = 3 * s[3], ks = s[3], ts = 1, layout_of_shape = "(N, J, 3, T)";
    offset = size_t(o.sample) * s[1] * s[2] * s[3];
  } else {
    std::string shape;
    for (size_t d : s) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    fail(Where{file}, "joint positions of shape (" + shape + "); expected (T, J, 3), (J, 3, T), (N, J, 3, T) or (N, T, J, 3)");
  }
  if (samples == 1 && o.sample != 0)
    fail(Where{file, 0, "load.sample"}, "sample " + std::to_string(o.sample) + ": the array " + layout_of_shape + " holds one motion (a batch is (N, J, 3, T) or (N, T, J, 3))");
  if (mdm.frames > 0) {  // MDM pads every sample to the longest; `lengths` says how much is motion
    if (mdm.frames < 2 || mdm.frames > frames)
      fail(Where{file, 0, "lengths"}, "sample " + std::to_string(o.sample) + " has length " + std::to_string(mdm.frames) +
                                          " (expected 2 to the array's " + std::to_string(frames) + " frames)");
    frames = mdm.frames;
  }
  if (frames < 2) fail(Where{file}, "joint positions with " + std::to_string(frames) + " frame(s); expected at least 2");

  JointLayout from_file;
  const JointLayout* layout = nullptr;
  if (is_joint_layout_file(o.layout)) {
    from_file = read_joint_layout(o.layout);
    layout = &from_file;
  } else if (!o.layout.empty()) {
    layout = find_joint_layout(o.layout);
    if (!layout)
      fail(Where{"", 0, "load.layout"},
           "unknown joint layout '" + printable(o.layout) + "' (expected " + joint_layout_list() + ", or a TOML layout file)");
  } else {
    for (const JointLayout& l : joint_layouts()) layout = size_t(l.joints) == joints ? &l : layout;
    if (!layout)
      fail(Where{file}, std::to_string(joints) + " joints per frame fit no joint layout (" + joint_layout_list() + "; " +
                            option_label("load.layout") + " names one or a TOML layout file)");
  }
  if (size_t(layout->joints) != joints)
    fail(Where{file, 0, "load.layout"},
         "has " + std::to_string(joints) + " joints; layout " + layout->name + " has " + std::to_string(layout->joints));

  const std::vector<double> v = a.to_doubles(file);
  auto at = [&](size_t t, int j) {
    const size_t i = offset + t * ts + size_t(j) * js;
    return Vec3(v[i], v[i + ks], v[i + 2 * ks]);
  };
  // One of the 21 in file coordinates (the up and unit checks never ask for a derived toe).
  auto blend = [&](size_t t, JointBlend b) {
    if (b.a == kDerivedToe) return Vec3(0.0);
    return at(t, b.a) + b.at * (at(t, b.b) - at(t, b.a));
  };
  for (size_t t = 0; t < frames; ++t)
    for (size_t j = 0; j < joints; ++j) {
      Vec3 p = at(t, int(j));
      if (!std::isfinite(p.x + p.y + p.z))
        fail(Where{file}, "joint " + std::to_string(j) + " of frame " + std::to_string(t) + " is not a finite number");
    }

  // Up: the axis along which the head stands farthest above the heels.
  const JointBlend head = layout->source[kHead], la = layout->source[kLAnkle], ra = layout->source[kRAnkle];
  Vec3 rise(0.0);
  for (size_t t = 0; t < frames; ++t) rise += blend(t, head) - 0.5 * (blend(t, la) + blend(t, ra));
  std::string up = o.up, up_why = "given";
  if (up.empty()) {
    up = std::abs(rise.z) > std::abs(rise.y) ? "z" : "y";
    up_why = "the head is above the feet along it";
    const double along = up == "z" ? rise.z : rise.y;
    if (!(along > 0))
      fail(Where{file}, "the head is below the feet along Y and Z: not a standing body in Y-up or Z-up (" + option_label("load.up") +
                            " names the axis)");
  } else if (up != "y" && up != "z") {
    fail(Where{"", 0, "load.up"}, "expected y or z, found '" + up + "'");
  }
  // Z up (x right, y forward) to Y up: (x, y, z) → (x, z, −y), a right-handed turn about X.
  auto y_up = [&](Vec3 p) { return up == "z" ? Vec3(p.x, p.z, -p.y) : p; };

  double leg = 0;
  const JointBlend hip = layout->source[kLHip], knee = layout->source[kLKnee];
  for (size_t t = 0; t < frames; ++t) leg += glm::length(blend(t, hip) - blend(t, knee)) + glm::length(blend(t, knee) - blend(t, la));
  leg /= double(frames);
  double unit = o.metres_per_unit;
  std::string unit_why = "given";
  if (unit <= 0) {
    // The unit that makes the leg closest to an adult's 0.85 m (in ratio).
    double best = 1e30;
    for (double u : {1.0, 0.01, 0.001}) {
      const double off = std::abs(std::log(leg * u / 0.85));
      if (off < best) best = off, unit = u;
    }
    if (!(leg > 0) || best > std::log(3.0))
      fail(Where{file}, "a leg (hip to knee to ankle) of " + format_number(leg, "%.3g") +
                            " file units fits neither metres, centimetres nor millimetres (" + option_label("load.metres_per_unit") +
                            " gives the unit)");
    unit_why = "leg " + format_number(leg * unit, "%.2f") + " m";
  }
  const double fps = o.array_fps > 0 ? o.array_fps : layout->fps;
  if (!is_frame_rate(fps)) fail(Where{"", 0, "load.array_fps"}, "expected a frame rate in " STRIDER_FRAME_RATE_RANGE);

  JointMotion m;
  m.name = mdm.text.empty() ? path.stem().string() : mdm.text;
  m.source = file;
  m.fps = fps;
  m.positions.resize(frames * kJoints);
  for (size_t t = 0; t < frames; ++t) {
    for (int j = 0; j < kJoints; ++j)
      if (layout->source[size_t(j)].a != kDerivedToe) m.at(int(t), j) = y_up(blend(t, layout->source[size_t(j)])) * unit;
    for (auto [toe, knee, ankle] : {std::array<int, 3>{kLToe, kLKnee, kLAnkle}, std::array<int, 3>{kRToe, kRKnee, kRAnkle}})
      if (layout->source[size_t(toe)].a == kDerivedToe)
        m.at(int(t), toe) = derive_toe(m.at(int(t), knee), m.at(int(t), ankle), m.at(int(t), kLHip), m.at(int(t), kRHip));
  }
  const std::string unit_name = unit == 1.0     ? "metres"
                                : unit == 0.01  ? "centimetres"
                                : unit == 0.001 ? "millimetres"
                                                : format_number(unit, "%.3g") + " m per unit";
  log_info(file + ": " + (mdm.text.empty() ? "" : "MDM sample '" + mdm.text + "', ") + layout->name + " joints " + layout_of_shape +
           (samples > 1 ? ", sample " + std::to_string(o.sample) + " of " + std::to_string(samples) : "") + ", " + std::to_string(frames) +
           " frames at " + format_number(fps, "%.3g") + " fps (" +
           (o.array_fps > 0 ? "given" : "the layout's; " + option_label("load.array_fps") + " sets it") + "), " + (up == "z" ? "Z" : "Y") +
           " up (" + up_why + "), " + unit_name + " (" + unit_why + ")");
  return m;
}

void write_joint_array(const std::filesystem::path& path, const JointMotion& motion, const JointLayout& layout, double fps) {
  STRIDER_CHECK(!layout.from21.empty(), "layout " + layout.name + " is read only");
  const JointMotion m = resample_joints(motion, fps > 0 ? fps : layout.fps);
  const size_t frames = size_t(m.frames()), joints = layout.from21.size();
  std::vector<float> v(frames * joints * 3);
  for (size_t t = 0; t < frames; ++t)
    for (size_t j = 0; j < joints; ++j) {
      const JointBlend b = layout.from21[j];
      const Vec3 p = m.at(int(t), b.a) + b.at * (m.at(int(t), b.b) - m.at(int(t), b.a));
      for (int k = 0; k < 3; ++k) v[(t * joints + j) * 3 + size_t(k)] = float(p[k]);
    }
  write_file_atomic(path, encode_npy(npy_float32(v, {frames, joints, 3})));
}

}  // namespace strider
