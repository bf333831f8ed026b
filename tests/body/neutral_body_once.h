// The generated neutral body, built once per test process: the body tests
// all pose the same one, and generating it is the slow part of each.
#pragma once
#include "body/neutral_body.h"

namespace strider::test {

inline const BodyModel& neutral_body() {
  static const BodyModel body = generate_neutral_body();
  return body;
}

}  // namespace strider::test
