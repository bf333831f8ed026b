// Rendering a shot end to end: every output, their sizes, the AOVs,
// determinism, and nothing written for bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "compose/exr_aovs.h"
#include "compose/picture.h"
#include "compose/video.h"
#include "core/error.h"
#include "core/files.h"
#include "motion/joint_arrays.h"
#include "shot/any_motion.h"
#include "shot/shot_render.h"
#include "shot/shot_sidecar.h"
#include "shot/view.h"
#include "shot_fixtures.h"

using namespace strider;

namespace {

ShotResult render_tiny(const test::ScratchDir& dir, const std::string& name, const std::string& extra = "") {
  RenderShotOptions o;
  o.out_root = dir / "out";
  return render_shot(read_shot(dir.write(name + ".toml", test::tiny_shot(name, extra))), o);
}

}  // namespace

TEST(ShotRender, WritesFramesStripSequenceAndSidecar) {
  test::ScratchDir dir;
  test::write_walks(dir);
  ShotResult r = render_tiny(dir, "tiny");
  EXPECT_EQ(r.frames, 10);  // 1 s at 10 fps
  EXPECT_EQ(r.panels, 2);
  Picture f = read_picture(r.dir / "frames" / "frame_00000.png");
  EXPECT_EQ(f.width, 128);  // two 64-pixel panels side by side
  EXPECT_EQ(f.height, 36);
  EXPECT_TRUE(std::filesystem::exists(r.dir / "frames" / "frame_00009.png"));
  EXPECT_FALSE(std::filesystem::exists(r.dir / "frames" / "frame_00010.png"));
  Picture strip = read_picture(r.dir / "strip.png");
  EXPECT_GT(strip.width, 3 * 36);  // three columns
  Picture seq = read_picture(r.dir / "sequence.png");
  EXPECT_EQ(seq.width, 128);
  EXPECT_EQ(seq.height, 64);
  std::ifstream in(r.dir / "shot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["input_hash"], r.input_hash);
  EXPECT_EQ(j["frames"], 10);
  EXPECT_EQ(j["inputs"].size(), 4u);  // shot, two motions, the body
  EXPECT_EQ(recorded_input_hash(r.dir / "shot.json"), r.input_hash);
}

TEST(ShotRender, RowsStackThePanels) {
  test::ScratchDir dir;
  test::write_walks(dir);
  ShotResult r = render_tiny(dir, "rows", "[layout]\nmode = \"rows\"\ncamera = \"fixed\"\n");
  Picture f = read_picture(r.dir / "frames" / "frame_00003.png");
  EXPECT_EQ(f.width, 64);
  EXPECT_EQ(f.height, 72);
}

TEST(ShotRender, SameBytesOnRerender) {
  test::ScratchDir dir;
  test::write_walks(dir);
  ShotResult a = render_tiny(dir, "again", "[layout]\ncamera = \"orbit\"\n");
  Picture first = read_picture(a.dir / "frames" / "frame_00005.png");
  std::string strip = read_file(a.dir / "strip.png");
  ShotResult b = render_tiny(dir, "again", "[layout]\ncamera = \"orbit\"\n");
  EXPECT_EQ(read_picture(b.dir / "frames" / "frame_00005.png").rgb, first.rgb);
  EXPECT_EQ(read_file(b.dir / "strip.png"), strip);
  EXPECT_EQ(a.input_hash, b.input_hash);
}

TEST(ShotRender, ExrCarriesDepthNormalAlbedoAndBodyIds) {
  test::ScratchDir dir;
  test::write_walks(dir);
  ShotResult r = render_tiny(dir, "aovs", "exr = true\n[layout]\nmode = \"world\"\nspacing = 1.0\n");
  ASSERT_EQ(r.panels, 1);
  ExrChannels e = read_exr_channels(r.dir / "exr" / "00_world" / "frame_00004.exr");
  EXPECT_EQ(e.width, 64);
  for (const char* c : {"R", "G", "B", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "id"})
    EXPECT_NE(std::find(e.names.begin(), e.names.end(), c), e.names.end()) << c;
  int ids[3] = {0, 0, 0};
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      float id = e.at(x, y, "id");
      ASSERT_TRUE(id == 0 || id == 1 || id == 2) << id;
      ids[int(id)]++;
      float z = e.at(x, y, "Z");
      EXPECT_GT(z, 0);
      if (z < 1e9f) {  // a hit: unit normal
        float nx = e.at(x, y, "N.X"), ny = e.at(x, y, "N.Y"), nz = e.at(x, y, "N.Z");
        EXPECT_NEAR(nx * nx + ny * ny + nz * nz, 1.0f, 1e-3f);
      }
    }
  EXPECT_GT(ids[0], 0);  // ground and sky
  EXPECT_GT(ids[1], 0);  // the body
  EXPECT_GT(ids[2], 0);  // the skeleton
  // The top row looks at the sky at this camera height: sky depth and zero albedo.
  EXPECT_FLOAT_EQ(e.at(0, 0, "Z"), AovImage::kSkyDepth);
  // The camera that traced frame 4, in the EXR header and in shot.json alike.
  ASSERT_EQ(r.cameras.size(), 1u);
  ASSERT_EQ(int(r.cameras[0].frames.size()), r.frames);
  const Camera& cam = r.cameras[0].frames[4];
  const ExrCameraMatrices m = exr_camera_matrices(cam, e.width, e.height);
  const std::vector<float> to_cam(m.world_to_camera.begin(), m.world_to_camera.end()),
      to_ndc(m.world_to_ndc.begin(), m.world_to_ndc.end());
  EXPECT_EQ(e.matrices.at("worldToCamera"), to_cam);
  EXPECT_EQ(e.matrices.at("worldToNDC"), to_ndc);
  nlohmann::json j = nlohmann::json::parse(read_file(r.dir / "shot.json"));
  ASSERT_EQ(j["cameras"].size(), 1u);
  EXPECT_EQ(j["cameras"][0]["exr"], "exr/00_world");
  ASSERT_EQ(j["cameras"][0]["eye"].size(), size_t(r.frames));
  EXPECT_FLOAT_EQ(j["cameras"][0]["eye"][4][1].get<float>(), cam.eye.y);
  EXPECT_FLOAT_EQ(j["cameras"][0]["target"][4][0].get<float>(), cam.target.x);
  EXPECT_FLOAT_EQ(j["cameras"][0]["vertical_fov_deg"].get<float>(), cam.vfov_deg);
}

TEST(ShotRender, VideoThroughFfmpeg) {
  if (find_ffmpeg().empty()) GTEST_SKIP() << "no ffmpeg on PATH";
  test::ScratchDir dir;
  test::write_walks(dir);
  auto path = dir.write("v.toml", test::tiny_shot("v") + "frames = false\n");
  std::string text = read_file(path);
  text.replace(text.find("video = []"), 10, "video = [\"mp4\", \"gif\"]");
  write_file_atomic(path, text);
  RenderShotOptions o;
  o.out_root = dir / "out";
  ShotResult v = render_shot(read_shot(path), o);
  EXPECT_GT(std::filesystem::file_size(v.dir / "v.mp4"), 1000u);
  EXPECT_GT(std::filesystem::file_size(v.dir / "v.gif"), 1000u);
  EXPECT_FALSE(std::filesystem::exists(v.dir / "frames"));  // frames = false: only the scratch frames, removed
  std::ifstream sidecar(v.dir / "shot.json");
  EXPECT_EQ(nlohmann::json::parse(sidecar)["versions"]["ffmpeg"].get<std::string>().rfind("ffmpeg version", 0), 0u);
  for (auto& e : std::filesystem::directory_iterator(v.dir))
    EXPECT_EQ(e.path().filename().string().rfind(".frames-tmp", 0), std::string::npos) << e.path();
  // ffprobe (Debian ships it with ffmpeg) reads the MP4 back as H.264 with 10
  // frames; without it the test ends as a skip that says why.
  std::filesystem::path log = dir / "probe.txt";
  int rc = run_program({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                        "stream=codec_name,nb_read_frames", "-of", "csv=p=0", (v.dir / "v.mp4").string()},
                       log);
  if (rc == 127) GTEST_SKIP() << "the MP4 and GIF were written, but ffprobe is not on PATH to read the MP4 back";
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(read_file(log), "h264,10\n");
}

TEST(ShotRender, BadInputWritesNothing) {
  test::ScratchDir dir;  // no walks written: the motion files are missing
  RenderShotOptions o;
  o.out_root = dir / "out";
  EXPECT_THROW(render_shot(read_shot(dir.write("bad.toml", test::tiny_shot("bad"))), o), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "bad"));
}

// `strider view` is a one-subject shot: its frames are the ones `strider
// render` draws for a shot that replays the clip and shows it, byte for byte.
TEST(ShotRender, ViewIsTheOneSubjectShotOfTheClip) {
  test::ScratchDir dir;
  test::write_walks(dir);
  JointMotion clip = load_any_motion(dir / "walk_b.npz");
  ViewOptions v;
  v.out_dir = dir / "view";
  v.width = 64, v.height = 36, v.spp = 1, v.fps = 10, v.strip_frames = 0;
  ViewResult vr = render_view(clip, v);
  EXPECT_EQ(vr.frames_written, 10);  // frames 0..59, every 6th
  RenderShotOptions o;
  o.out_root = dir / "out";
  ShotResult r = render_shot(read_shot(dir.write("walk_b.toml",
                                                 "replay = \"walk_b.npz\"\n[shot]\nsize = [64, 36]\nspp = 1\nfps = 10\n"
                                                 "[[subject]]\nkind = \"motion\"\nfile = \"walk_b.npz\"\nshow = \"skeleton\"\nlabel = \"" +
                                                     clip.name +
                                                     "\"\ncolour = [0.62, 0.5, 0.42]\nlock_feet = false\n"
                                                     "[output]\nstrip = 0\nsequence = 0\nvideo = []\n")),
                             o);
  ASSERT_EQ(r.frames, 10);
  for (int k = 0; k < vr.frames_written; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    EXPECT_EQ(read_file(dir / "view" / "frames" / name), read_file(r.dir / "frames" / name)) << name;
  }
}

// Rendering into a folder an earlier run filled: the folder ends with this
// run's outputs alone (a 0.5 s render after a 1 s one keeps 5 frames, not 10),
// and a killed run's scratch frames are gone.
TEST(ShotRender, ARerenderLeavesOnlyItsOwnOutputs) {
  test::ScratchDir dir;
  test::write_walks(dir);
  RenderShotOptions o;
  o.out_root = dir / "out";
  const std::filesystem::path file = dir.write("again.toml", test::tiny_shot("again", "exr = true\n"));
  ShotResult first = render_shot(read_shot(file), o);
  ASSERT_EQ(first.frames, 10);
  ensure_directory(first.dir / ".frames-tmp");  // as a killed video-only render leaves it
  write_file_atomic(first.dir / ".frames-tmp" / "frame_00000.png", "partial");
  ShotOverrides shorter;
  shorter.seconds = 0.5;
  ShotResult second = render_shot(
      read_shot(
          dir.write("again.toml", test::tiny_shot("again", "").replace(test::tiny_shot("again", "").find("strip = 3"), 9, "strip = 0")),
          shorter),
      o);
  ASSERT_EQ(second.frames, 5);
  auto count = [](const std::filesystem::path& folder) {
    int n = 0;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(folder, ec); !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
      ++n;
    return n;
  };
  EXPECT_EQ(count(second.dir / "frames"), 5);
  EXPECT_FALSE(std::filesystem::exists(second.dir / "exr")) << "this run wrote no EXRs";
  EXPECT_FALSE(std::filesystem::exists(second.dir / "strip.png")) << "nor a strip";
  EXPECT_TRUE(std::filesystem::exists(second.dir / "sequence.png"));
  EXPECT_FALSE(std::filesystem::exists(second.dir / ".frames-tmp"));
  nlohmann::json j = nlohmann::json::parse(read_file(second.dir / "shot.json"));
  EXPECT_EQ(j["frames"], 5);
}

// --seconds 1e9 renders to the motion's end: the range is clamped in doubles,
// not wrapped around in an int (issue 13: "starts after the motion ends").
TEST(ShotRender, AHugeEndIsTheMotionsEnd) {
  ShotSpec shot;
  shot.quality.fps = 30;
  shot.end_s = 1e9;
  std::vector<int> frames = shot_frames(shot, 600);
  ASSERT_EQ(frames.size(), 300u);
  EXPECT_EQ(frames.back(), 598);
  shot.start_s = 1e9;
  EXPECT_THROW(shot_frames(shot, 600), InputError);
}

// `[output] metrics = true`: every subject scored against the shot's ground
// truth, the same table `strider metrics` writes; a HumanML3D-style array
// is one of the subjects.
TEST(ShotRender, MetricsScoreEverySubjectAgainstTheTruth) {
  test::ScratchDir dir;
  test::write_walks(dir);
  write_joint_array(dir / "walk_a_smpl22.npy", load_any_motion(dir / "walk_a.npz"), *find_joint_layout("smpl22"));
  RenderShotOptions o;
  o.out_root = dir / "out";
  ShotResult r =
      render_shot(read_shot(dir.write("scored.toml",
                                      "replay = \"walk_a.npz\"\n[shot]\nsize = [32, 18]\nspp = 1\nfps = 10\n"
                                      "[[subject]]\nkind = \"truth\"\nshow = \"skeleton\"\nlabel = \"truth\"\nlock_feet = false\n"
                                      "[[subject]]\nkind = \"motion\"\nfile = \"walk_a_smpl22.npy\"\nshow = \"skeleton\"\n"
                                      "label = \"array\"\nlock_feet = false\n"
                                      "[[subject]]\nkind = \"motion\"\nfile = \"walk_b.npz\"\nshow = \"skeleton\"\nlabel = \"other\"\n"
                                      "[output]\nstrip = 0\nsequence = 0\nvideo = []\nframes = false\nmetrics = true\n")),
                  o);
  auto table = test::read_csv_table(r.dir / "metrics.csv");
  ASSERT_TRUE(table.count("truth: truth") && table.count("array") && table.count("other")) << read_file(r.dir / "metrics.csv");
  EXPECT_EQ(table["truth: truth"].count("mpjpe_cm"), 0u);
  EXPECT_LT(table["array"].at("mpjpe_cm"), 3.0);  // the truth itself, through 20 fps and estimated hand tips
  EXPECT_GT(table["other"].at("world_mpjpe_cm"), 5 * table["array"].at("world_mpjpe_cm"));  // slower, and turning away
  EXPECT_GT(table["other"].at("turn_rmse_deg_s"), 20);  // walk_b turns at 0.6 rad/s, the truth walks straight
  EXPECT_NE(read_file(r.dir / "shot.json").find("metrics.md"), std::string::npos) << "shot.json lists the tables";
}

// shot.json names its settings as the shot file does (issue 15 item 6).
TEST(ShotRender, SidecarNamesLayoutAndCameraByName) {
  test::ScratchDir dir;
  test::write_walks(dir);
  RenderShotOptions o;
  o.out_root = dir / "out";
  ShotResult r = render_shot(
      read_shot(dir.write("named.toml", test::tiny_shot("named", "frames = false\n") + "[layout]\nmode = \"rows\"\ncamera = \"fixed\"\n")),
      o);
  std::ifstream in(r.dir / "shot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["settings"]["layout"], "rows");
  EXPECT_EQ(j["settings"]["camera"], "fixed");
}
