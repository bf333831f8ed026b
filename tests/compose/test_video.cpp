// encode_video when ffmpeg fails mid-encode (issue 16): a located error that
// names the video and quotes ffmpeg's own words, and nothing left behind, not
// the half-written video nor its temporary or log. The ffmpeg here is a stub
// on PATH that writes part of its output and dies, as a full disk does.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "compose/video.h"
#include "core/error.h"
#include "test_support.h"

using namespace strider;

TEST(Video, FfmpegFailingMidEncodeIsALocatedErrorAndLeavesNothing) {
  test::ScratchDir dir;
  // The stub writes half a file to its last argument (the temporary video),
  // complains on stderr and exits 1.
  auto stub = dir.write("bin/ffmpeg",
                        "#!/bin/sh\n"
                        "for last; do :; done\n"
                        "printf 'half a video' > \"$last\"\n"
                        "echo 'av_interleaved_write_frame(): No space left on device' >&2\n"
                        "exit 1\n");
  chmod(stub.c_str(), 0755);
  std::filesystem::create_directories(dir / "out");
  const std::filesystem::path video = dir / "out" / "walk.mp4";
  {
    test::ScopedEnv path("PATH", (dir / "bin").c_str());
    ASSERT_EQ(find_ffmpeg(), stub);
    try {
      encode_video((dir / "frames" / "frame_%05d.png").string(), video);
      ADD_FAILURE() << "a failed encode passed";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(video.string() + ": ffmpeg failed (exit 1)", 0), 0u) << msg;
      EXPECT_NE(msg.find("No space left on device"), std::string::npos) << "ffmpeg's own words: " << msg;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(video));
  int left = 0;
  for (auto& e : std::filesystem::directory_iterator(dir / "out")) {
    ADD_FAILURE() << "left behind: " << e.path();
    ++left;
  }
  EXPECT_EQ(left, 0);
}
