#include "compose/gltf_export.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "core/files.h"

namespace strider {

namespace {

// Appends raw bytes to buffer 0 (4-byte aligned) and returns a new buffer view.
int add_view(tinygltf::Model& m, const void* data, size_t bytes, int target) {
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  if (target) v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, size_t count, std::vector<double> min = {},
                 std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

}  // namespace

GltfExportInfo write_body_glb(const std::filesystem::path& path, const BodyModel& b, const BodyFit& fit, double fps,
                              const std::string& name) {
  if (fit.poses.empty()) fail(Where{path.string(), 0, "motion"}, "no frames to export");
  const BodyShape shape = shape_body(b, fit.betas);
  const int V = b.vertices(), F = int(b.faces.rows()), N = int(fit.poses.size()), J = b.joints();
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "strider";
  m.buffers.resize(1);

  // Mesh: positions, normals, the 4 largest weights per vertex (renormalized).
  std::vector<float> pos(size_t(V) * 3), nor(size_t(V) * 3), wts(size_t(V) * 4);
  std::vector<uint16_t> jts(size_t(V) * 4);
  MatrixXdR normals;
  vertex_normals(shape.vertices, b.faces, normals);
  std::vector<double> lo(3, 1e30), hi(3, -1e30);
  for (int v = 0; v < V; ++v) {
    for (int c = 0; c < 3; ++c) {
      pos[size_t(v) * 3 + size_t(c)] = float(shape.vertices(v, c));
      nor[size_t(v) * 3 + size_t(c)] = float(normals(v, c));
      lo[size_t(c)] = std::min(lo[size_t(c)], double(pos[size_t(v) * 3 + size_t(c)]));
      hi[size_t(c)] = std::max(hi[size_t(c)], double(pos[size_t(v) * 3 + size_t(c)]));
    }
    std::vector<std::pair<double, int>> w(static_cast<size_t>(J));
    for (int j = 0; j < J; ++j) w[size_t(j)] = {b.weights(v, j), j};
    std::partial_sort(w.begin(), w.begin() + 4, w.end(), [](auto& x, auto& y) { return x.first > y.first; });
    double sum = w[0].first + w[1].first + w[2].first + w[3].first;
    for (int k = 0; k < 4; ++k) {
      float weight = float(sum > 0 ? w[size_t(k)].first / sum : (k == 0 ? 1.0 : 0.0));
      wts[size_t(v) * 4 + size_t(k)] = weight;
      jts[size_t(v) * 4 + size_t(k)] = weight > 0 ? uint16_t(w[size_t(k)].second) : 0;  // unused slots name joint 0
    }
  }
  std::vector<uint32_t> idx(b.faces.data(), b.faces.data() + b.faces.size());
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = add_accessor(m, add_view(m, pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, size_t(V), lo, hi);
  prim.attributes["NORMAL"] = add_accessor(m, add_view(m, nor.data(), nor.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, size_t(V));
  prim.attributes["JOINTS_0"] = add_accessor(m, add_view(m, jts.data(), jts.size() * 2, TINYGLTF_TARGET_ARRAY_BUFFER),
                                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, size_t(V));
  prim.attributes["WEIGHTS_0"] = add_accessor(m, add_view(m, wts.data(), wts.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, size_t(V));
  prim.indices = add_accessor(m, add_view(m, idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
  tinygltf::Material mat;
  mat.name = "skin";
  mat.pbrMetallicRoughness.baseColorFactor = {0.62, 0.5, 0.42, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.7;
  m.materials.push_back(mat);
  prim.material = 0;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);

  // Skeleton nodes 0..J−1 (rest: translation from the parent joint), then the mesh node.
  for (int j = 0; j < J; ++j) {
    tinygltf::Node n;
    n.name = b.layout().names[size_t(j)];
    Eigen::Vector3d t = b.parents[size_t(j)] < 0 ? shape.joints[size_t(j)]
                                                 : Eigen::Vector3d(shape.joints[size_t(j)] - shape.joints[size_t(b.parents[size_t(j)])]);
    n.translation = {t.x(), t.y(), t.z()};
    for (int c = 0; c < J; ++c)
      if (b.parents[size_t(c)] == j) n.children.push_back(c);
    m.nodes.push_back(n);
  }
  tinygltf::Node mesh_node;
  mesh_node.name = name + "_mesh";
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  m.nodes.push_back(mesh_node);
  // Inverse bind matrices: the rest pose has no rotation, so each is a translation by −J.
  std::vector<float> ibm(size_t(J) * 16, 0.f);
  for (int j = 0; j < J; ++j) {
    float* a = ibm.data() + size_t(j) * 16;  // column-major
    a[0] = a[5] = a[10] = a[15] = 1.f;
    for (int c = 0; c < 3; ++c) a[12 + c] = float(-shape.joints[size_t(j)][c]);
  }
  tinygltf::Skin skin;
  skin.name = name + "_skeleton";
  skin.skeleton = 0;
  for (int j = 0; j < J; ++j) skin.joints.push_back(j);
  skin.inverseBindMatrices = add_accessor(m, add_view(m, ibm.data(), ibm.size() * 4, 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                          TINYGLTF_TYPE_MAT4, size_t(J));
  m.skins.push_back(skin);

  // Animation: one time track shared by every channel.
  std::vector<float> times(static_cast<size_t>(N));
  for (int f = 0; f < N; ++f) times[size_t(f)] = float(f / fps);
  int time_acc = add_accessor(m, add_view(m, times.data(), times.size() * 4, 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                              TINYGLTF_TYPE_SCALAR, size_t(N), {0.0}, {double(times.back())});
  tinygltf::Animation anim;
  anim.name = name;
  // One LINEAR sampler over the shared times, and the channel driving `node`'s `path` with it.
  auto add_channel = [&](const std::vector<float>& values, int type, int node, const char* path) {
    tinygltf::AnimationSampler s;
    s.input = time_acc;
    s.output = add_accessor(m, add_view(m, values.data(), values.size() * 4, 0), TINYGLTF_COMPONENT_TYPE_FLOAT, type, size_t(N));
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel ch;
    ch.sampler = int(anim.samplers.size() - 1);
    ch.target_node = node;
    ch.target_path = path;
    anim.channels.push_back(ch);
  };
  for (int j = 0; j < J; ++j) {
    std::vector<float> q(size_t(N) * 4);
    Eigen::Quaterniond prev(1, 0, 0, 0);
    for (int f = 0; f < N; ++f) {
      Eigen::Quaterniond r(fit.poses[size_t(f)].rotations[size_t(j)]);
      r.normalize();
      if (prev.dot(r) < 0) r.coeffs() *= -1;  // the short way round between keys
      prev = r;
      q[size_t(f) * 4 + 0] = float(r.x());
      q[size_t(f) * 4 + 1] = float(r.y());
      q[size_t(f) * 4 + 2] = float(r.z());
      q[size_t(f) * 4 + 3] = float(r.w());
    }
    add_channel(q, TINYGLTF_TYPE_VEC4, j, "rotation");
  }
  std::vector<float> tr(size_t(N) * 3);
  for (int f = 0; f < N; ++f)
    for (int c = 0; c < 3; ++c) tr[size_t(f) * 3 + size_t(c)] = float(shape.joints[kPelvis][c] + fit.poses[size_t(f)].translation[c]);
  add_channel(tr, TINYGLTF_TYPE_VEC3, 0, "translation");
  m.animations.push_back(anim);

  tinygltf::Scene scene;
  scene.name = name;
  scene.nodes = {0, J};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  AtomicOutput out(path);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&m, out.temp().string(), true, true, false, true))
    fail(Where{path.string()}, "tinygltf could not write the .glb");
  out.commit();
  GltfExportInfo info;
  info.vertices = V;
  info.triangles = F;
  info.joints = J;
  info.frames = N;
  info.seconds = N / fps;
  return info;
}

}  // namespace strider
