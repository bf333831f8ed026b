#include "shot/body_show.h"

#include <Eigen/Geometry>
#include <cmath>

#include "body/skinning.h"
#include "compose/picture.h"
#include "compose/strip.h"
#include "core/log.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/body_scene.h"

namespace strider {

namespace {

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * 3.14159265358979323846 / 180, axis.normalized()).toRotationMatrix();
}

// A mid-stride pose: left leg forward, right back, knees and elbows bent,
// arms down from the T-pose.
BodyPose walking_pose() {
  BodyPose p;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Z = Eigen::Vector3d::UnitZ();
  p.rotations[kLHipS] = rot(X, -30);
  p.rotations[kRHipS] = rot(X, 20);
  p.rotations[kLKneeS] = rot(X, 15);
  p.rotations[kRKneeS] = rot(X, 60);
  p.rotations[kLShoulderS] = rot(Z, -70) * rot(X, 0);
  p.rotations[kRShoulderS] = rot(Z, 70);
  p.rotations[kLElbowS] = rot(Eigen::Vector3d::UnitY(), 40);
  p.rotations[kRElbowS] = rot(Eigen::Vector3d::UnitY(), -40);
  return p;
}

Picture render_panel(const BodyModel& body, const std::vector<double>& betas, const BodyPose& pose, const Camera& cam,
                     const BodyShowOptions& o) {
  BodyShape shape = shape_body(body, betas);
  PosedBody posed;
  pose_body(body, shape, pose, posed);
  SceneDesc scene;
  scene.meshes.push_back(body_mesh(body, posed, Colour(0.62f, 0.5f, 0.42f)));
  EmbreeScene es(scene);
  RenderSettings s;
  s.width = o.panel_width;
  s.height = o.panel_height;
  s.spp = o.spp;
  return to_picture(render_image(es, cam, s, 1));
}

}  // namespace

void render_body_show(const BodyModel& body, const std::filesystem::path& out, const BodyShowOptions& o) {
  // One camera for every panel, framing the rest pose with room to grow, so
  // the shapes compare by size too.
  Eigen::Vector3d lo = body.v_template.colwise().minCoeff(), hi = body.v_template.colwise().maxCoeff();
  Eigen::Vector3d mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) * 1.12;
  Camera cam = frame_box(glm::vec3(float(mid.x() - half.x()), 0.f, float(mid.z() - half.z())),
                         glm::vec3(float(mid.x() + half.x()), float(2 * half.y()), float(mid.z() + half.z())),
                         float(o.panel_width) / float(o.panel_height));
  std::vector<StripPanel> panels;
  panels.push_back({render_panel(body, {}, BodyPose(), cam, o), "rest pose"});
  panels.push_back({render_panel(body, {}, walking_pose(), cam, o), "posed"});
  for (int k = 0; k < std::min(o.shapes, body.shapes()); ++k)
    for (double v : {-2.0, 2.0}) {
      std::vector<double> betas(size_t(k + 1), 0.0);
      betas[size_t(k)] = v;
      std::string name = k < int(body.shape_names.size()) ? body.shape_names[size_t(k)] : "beta" + std::to_string(k);
      panels.push_back({render_panel(body, betas, BodyPose(), cam, o), name + (v < 0 ? " -2" : " +2")});
    }
  write_picture(out, make_strip(panels, body.source + ": " + std::to_string(body.vertices()) + " vertices, " +
                                            std::to_string(body.shapes()) + " shapes", o.panel_height));
}

}  // namespace strider
