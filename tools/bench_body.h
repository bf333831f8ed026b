// strider-bench body: skinning + normals per frame and fitting per frame
// (ms), and on the test subjects' clips the fit error (the body's markers,
// joint + fitted offset, vs the targets; mean, max) and foot skating of the
// mocap, of the foot-locked joints and of the fitted body's markers.
#pragma once
#include <string>

namespace strider::bench {

int bench_body(const std::string& body, const std::string& data, int repeat);

}  // namespace strider::bench
