// `strider render`, `strider batch` and `strider golden` from the command
// line: outputs where the user asked, overrides, exit codes, and errors
// that name the file, line and key while writing nothing.
#include <gtest/gtest.h>

#include "compose/picture.h"
#include "core/files.h"
#include "shot/shot_fixtures.h"

using namespace strider;

TEST(CliRender, RendersAShotWithOverrides) {
  test::ScratchDir dir;
  test::write_walks(dir);
  auto shot = dir.write("walks.toml", test::tiny_shot("walks"));
  std::string out;
  ASSERT_EQ(test::run_strider("render -q " + shot.string() + " -o " + (dir / "out").string() + " --size 48x32 --seconds 0.5", &out), 0)
      << out;
  Picture f = read_picture(dir / "out" / "walks" / "frames" / "frame_00000.png");
  EXPECT_EQ(f.width, 96);
  EXPECT_EQ(f.height, 32);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "walks" / "frames" / "frame_00004.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "walks" / "frames" / "frame_00005.png"));  // --seconds 0.5 at 10 fps
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "walks" / "shot.json"));
  EXPECT_EQ(test::run_strider("render --help", &out), 0);
  EXPECT_NE(out.find("--quality"), std::string::npos);
}

TEST(CliRender, BadShotIsAClearErrorAndWritesNothing) {
  test::ScratchDir dir;
  auto shot = dir.write("bad.toml", "[[segment]]\nduration = 1\n[output]\nstrip = \"eight\"\n");
  std::string out;
  EXPECT_EQ(test::run_strider("render " + shot.string() + " -o " + (dir / "out").string(), &out), 2);
  EXPECT_NE(out.find("bad.toml:4: output.strip: expected a whole number"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_EQ(test::run_strider("render " + shot.string() + " --size 10x", &out), 2);
  EXPECT_NE(out.find("--size"), std::string::npos) << out;
  // A bound, not a 300-digit range (issue 17).
  EXPECT_EQ(test::run_strider("render " + shot.string() + " --seconds 0", &out), 2);
  EXPECT_NE(out.find("--seconds: expected a number of seconds > 0, found 0"), std::string::npos) << out;
}

TEST(CliRender, BatchShardsAndGolden) {
  test::ScratchDir dir;
  test::write_walks(dir);
  dir.write("a.toml", test::tiny_shot("a"));
  dir.write("b.toml", test::tiny_shot("b"));
  auto manifest = dir.write("m.toml", "out = \"renders\"\n[[shot]]\nglob = \"*.toml\"\n");
  std::string out;
  // m.toml matches its own glob but is not a shot: with --fail-fast the batch
  // names it and renders nothing; without, it renders the others and still fails.
  EXPECT_EQ(test::run_strider("batch -q " + manifest.string() + " --fail-fast", &out), 2);
  EXPECT_NE(out.find("m.toml"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "renders"));
  EXPECT_EQ(test::run_strider("batch -q " + manifest.string() + " -o " + (dir / "all").string(), &out), 2);
  EXPECT_NE(out.find("1 of 3 shots failed: "), std::string::npos) << out;
  EXPECT_NE(out.find("m.toml"), std::string::npos) << out;
  // The summary is one line, its failures named on it (not an escaped "\n").
  const std::string summary = out.substr(out.find("1 of 3 shots failed"));
  EXPECT_NE(summary.substr(0, summary.find('\n')).find("m.toml"), std::string::npos) << out;
  EXPECT_EQ(out.find("\\n"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "all" / "a" / "shot.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "all" / "b" / "shot.json"));
  manifest = dir.write("m.toml", "out = \"renders\"\n[[shot]]\nglob = \"[ab].toml\"\n");
  ASSERT_EQ(test::run_strider("batch -q " + manifest.string() + " --shard 2/2", &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "renders" / "b" / "shot.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "renders" / "a"));
  EXPECT_TRUE(std::filesystem::exists(dir / "renders" / "index.html"));
  EXPECT_EQ(test::run_strider("batch -q " + manifest.string() + " --shard 3/2", &out), 2);
  // golden: write, then compare clean; the report lands where asked.
  const std::string golden =
      "golden -q " + (dir / "a.toml").string() + " --goldens " + (dir / "g").string() + " --report " + (dir / "report").string();
  ASSERT_EQ(test::run_strider(golden + " --update-goldens", &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "g" / "a" / "strip.png"));
  EXPECT_EQ(test::run_strider(golden, &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "index.html"));
}

// Issue 13 item 8: a whole shot (synthesis with the refinement, body fits,
// tracing, stills, EXRs) gives the same bytes on one thread and on two.
TEST(CliRender, SameBytesOnOneAndTwoThreads) {
  test::ScratchDir dir;
  const std::filesystem::path models = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "models";
  if (!std::filesystem::exists(models / "tae_mapper.safetensors")) GTEST_SKIP() << "no shipped weights";
  auto shot = dir.write("threads.toml",
                        "[[segment]]\nduration = 1.0\nforward = 1.2\nturn = 30\n"
                        "[shot]\nsize = [48, 32]\nspp = 1\nfps = 10\n"
                        "[[subject]]\nkind = \"tae\"\n[[subject]]\nkind = \"convae\"\nshow = \"both\"\n"
                        "[output]\nexr = true\nstrip = 2\nsequence = 2\nvideo = []\n");
  std::string out;
  for (int threads : {1, 2})
    ASSERT_EQ(test::run_strider("--threads " + std::to_string(threads) + " render -q " + shot.string() + " -o " +
                                    (dir / ("t" + std::to_string(threads))).string(),
                                &out),
              0)
        << out;
  int compared = 0;
  for (auto& e : std::filesystem::recursive_directory_iterator(dir / "t1" / "threads")) {
    if (!e.is_regular_file() || e.path().filename() == "shot.json") continue;
    const std::filesystem::path other = dir / "t2" / "threads" / std::filesystem::relative(e.path(), dir / "t1" / "threads");
    EXPECT_EQ(read_file(e.path()), read_file(other)) << other;
    ++compared;
  }
  EXPECT_GE(compared, 10 + 2 * 10 + 2) << "frames, EXRs of both panels, strip and sequence";
}

// MDM's results.npy as shot subjects: `sample` picks one, and a subject
// without a label is labelled with its sample's prompt (docs/bring-your-own.md).
TEST(CliRender, MdmSamplesAreSubjectsLabelledWithTheirPrompts) {
  test::ScratchDir dir;
  const std::string mdm = (std::filesystem::path(STRIDER_SOURCE_DIR) / "scenes" / "examples" / "mdm_results.npy").string();
  const auto shot = dir.write("mdm.toml", "[[segment]]\nduration = 1\nforward = 1\n[shot]\nsize = [48, 32]\nspp = 1\nfps = 5\n"
                                          "[[subject]]\nkind = \"motion\"\nfile = \"" + mdm + "\"\nsample = 1\n"
                                          "[[subject]]\nkind = \"motion\"\nfile = \"" + mdm + "\"\nlabel = \"mine\"\n"
                                          "[output]\nvideo = []\nstrip = 0\nsequence = 0\nframes = false\nmetrics = true\n");
  std::string out;
  ASSERT_EQ(test::run_strider("render -q " + shot.string() + " -o " + (dir / "out").string(), &out), 0) << out;
  const std::string table = read_file(dir / "out" / "mdm" / "metrics.md");
  EXPECT_NE(table.find("| the same walk, two seconds shorter | 115 |"), std::string::npos) << table;  // sample 1: 39 frames at 20 fps
  EXPECT_NE(table.find("| mine | 235 |"), std::string::npos) << table;
  dir.write("bad.toml", "[[segment]]\nduration = 1\n[[subject]]\nkind = \"tae\"\nsample = 1\n");
  EXPECT_EQ(test::run_strider("render " + (dir / "bad.toml").string() + " -o " + (dir / "out2").string(), &out), 2);
  EXPECT_NE(out.find("bad.toml:5: subject[0].sample: only truth and motion subjects read a file's samples"), std::string::npos) << out;
}
