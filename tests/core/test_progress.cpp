// Progress in a log (stderr not a terminal, as under ctest and CI): a line
// every `line_seconds`, and a final line only when it says something new.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "core/log.h"

using namespace strider;

namespace {
int lines_with(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST(Progress, ALogGetsTheLastCountOnce) {
  if (isatty(STDERR_FILENO)) GTEST_SKIP() << "stderr is a terminal: progress redraws one line there";
  set_quiet(false);
  // Each step takes longer than the line interval, so every step prints,
  // the last one included; finishing must not print "step 3/3" again.
  testing::internal::CaptureStderr();
  {
    Progress p("step", 3, "steps", 0.05);
    std::this_thread::sleep_for(std::chrono::milliseconds(1050));  // progress stays silent for the first second
    for (int i = 0; i < 3; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
      p.advance();
    }
  }
  std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(lines_with(log, "step 3/3 steps"), 1) << log;
  EXPECT_EQ(lines_with(log, "step 1/3 steps"), 1) << log;
  // When the last step did not print, the final line does.
  testing::internal::CaptureStderr();
  {
    Progress p("step", 3, "steps", 60.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1050));
    p.advance(3);
  }
  log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(lines_with(log, "step 3/3 steps"), 1) << log;
}
