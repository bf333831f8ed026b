// STRIDER_CHECK (core/check.h) and option labels (core/option_label.h).
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/error.h"
#include "core/option_label.h"

namespace strider {

TEST(Check, AFailedCheckIsAnInternalErrorNamingItsLineAndCondition) {
  const int line = __LINE__ + 2;
  try {
    STRIDER_CHECK(1 + 1 == 3, "arithmetic holds");
    FAIL() << "a false check passed";
  } catch (const InputError&) {
    FAIL() << "a programmer error must not read as the user's";
  } catch (const InternalError& e) {
    EXPECT_EQ(std::string(e.what()), "tests/core/test_check.cpp:" + std::to_string(line) + ": check failed: 1 + 1 == 3: arithmetic holds");
  }
  EXPECT_NO_THROW(STRIDER_CHECK(2 + 2 == 4, "never built"));
}

TEST(Check, ErrorsNameTheOptionAsTheFrontEndLabelledIt) {
  try {
    fail(Where{"clip.bvh", 0, "test.some_option"}, "expected more");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "clip.bvh: test.some_option: expected more");
    EXPECT_EQ(e.where().field, "test.some_option");
    EXPECT_EQ(e.message(), "expected more");
  }
  set_option_label("test.some_option", "--some-option");
  try {
    fail(Where{"clip.bvh", 0, "test.some_option"}, "expected more");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "clip.bvh: --some-option: expected more");
  }
  set_option_label("test.some_option", "test.some_option");
}

}  // namespace strider
