#include "tools/cli_body.h"

#include <chrono>
#include <memory>

#include "body/body_model.h"
#include "body/neutral_body.h"
#include "body/surface_mesh.h"
#include "core/files.h"
#include "core/log.h"
#include "shot/body_show.h"

namespace strider::cli {

std::function<bool()> add_body_commands(CLI::App& app) {
  struct Args {
    std::string out = "renders/strider_neutral.npz", file;
    NeutralBodyOptions gen;
    std::string picture = "renders/body_show.png";
    BodyShowOptions show;
  };
  auto a = std::make_shared<Args>();
  auto* body = app.add_subcommand("body", "SMPL-style bodies: generate strider's default body, describe or render a body file");
  body->require_subcommand(1);
  auto* gen = body->add_subcommand("generate", "rebuild the default body from code, beside the shipped one, and compare them");
  gen->add_option("-o,--out", a->out,
                  "output .npz (official SMPL layout); the default is beside, not over, the tracked smpl/strider_neutral.npz")
      ->default_val(a->out);
  gen->add_option("--height", a->gen.height, "stature, m")->default_val(a->gen.height);
  gen->add_option("--cell", a->gen.cell, "meshing grid cell, m (smaller: more vertices)")
      ->default_val(a->gen.cell)
      ->check(CLI::Range(0.004, 0.05));
  auto* show = body->add_subcommand("show", "render the rest pose, a posed body and shapes at ±2 into one image");
  show->add_option("FILE", a->file, "body .npz")->default_val(default_body_path().string());
  show->add_option("-o,--out", a->picture, "output image")->default_val("renders/body_show.png");
  show->add_option("--shapes", a->show.shapes, "shape directions to show")->default_val(a->show.shapes);
  auto* info = body->add_subcommand("info", "vertices, faces, shapes, joints and checks of a body .npz");
  info->add_option("FILE", a->file, "body .npz (ours or a converted SMPL)")->required();
  return [a, body, gen, info, show]() {
    if (!*body) return false;
    if (*gen) {
      auto t0 = std::chrono::steady_clock::now();
      BodyModel b = generate_neutral_body(a->gen);
      write_body_npz(a->out, b);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char buf[256];
      std::snprintf(buf, sizeof buf, "wrote %s: %d vertices, %d faces, %d shapes, in %.1f s", a->out.c_str(), b.vertices(),
                    int(b.faces.rows()), b.shapes(), s);
      log_info(buf);
      // Against the shipped body: the same bytes on this CPU, or say how to replace it.
      const std::filesystem::path shipped = default_body_path();
      std::error_code ec;
      if (std::filesystem::is_regular_file(shipped, ec) && !std::filesystem::equivalent(shipped, a->out, ec)) {
        if (read_file(shipped) == read_file(a->out))
          log_info("the same bytes as " + shipped.string());
        else
          log_info("differs from " + shipped.string() +
                   " (another CPU may round the last bit differently); copy it there to replace the shipped body");
      }
    } else if (*show) {
      BodyModel b = read_body_npz(a->file);
      std::filesystem::path out = a->picture;
      if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
      render_body_show(b, out, a->show);
      log_info("wrote " + out.string());
    } else if (*info) {
      BodyModel b = read_body_npz(a->file);
      TriangleMesh m{b.v_template, b.faces};
      Eigen::Vector3d lo = b.v_template.colwise().minCoeff(), hi = b.v_template.colwise().maxCoeff();
      std::printf("%s: %s layout, %d joints, %d vertices, %d faces, %d shapes%s, pose correctives: %s\n", a->file.c_str(),
                  b.layout().name.c_str(), b.joints(), b.vertices(), int(b.faces.rows()), b.shapes(),
                  b.shape_names.empty() ? "" : " (named)", b.posedirs.size() ? "yes" : "no");
      std::printf("extent: x %.3f..%.3f, y %.3f..%.3f, z %.3f..%.3f m; watertight: %s; volume %.4f m³\n", lo.x(), hi.x(), lo.y(), hi.y(),
                  lo.z(), hi.z(), is_watertight(m) ? "yes" : "no", signed_volume(m));
      for (size_t i = 0; i < b.shape_names.size(); ++i) std::printf("  β%zu %s\n", i, b.shape_names[i].c_str());
    }
    return true;
  };
}

}  // namespace strider::cli
