// A posed body as a render mesh: skinned vertices and normals (body/) into
// render/'s Mesh, in floats.
#pragma once
#include "body/skinning.h"
#include "render/scene.h"

namespace strider {

Mesh body_mesh(const BodyModel& body, const PosedBody& posed, Colour colour);

}  // namespace strider
