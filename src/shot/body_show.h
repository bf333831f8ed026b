// `strider body show`: one picture of a body file: the rest pose, a walking
// pose (knees, elbows, hips and shoulders bent, to judge the blend weights),
// and each of the first shape directions at −2 and +2, labelled.
#pragma once
#include <filesystem>

#include "body/body_model.h"

namespace strider {

struct BodyShowOptions {
  int panel_width = 360, panel_height = 420, spp = 16, shapes = 4;
};

void render_body_show(const BodyModel& body, const std::filesystem::path& out, const BodyShowOptions& options = {});

}  // namespace strider
