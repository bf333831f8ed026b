// The trained control range and its cache (synth/control_range.h): the cache
// gives back exactly what reading the clips gives, is really read, misses
// when the data changes, and never makes a damaged or unwritable cache an
// error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/safetensors.h"
#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "synth/control_range.h"
#include "test_support.h"

using namespace strider;

namespace {

// A data folder of two walks (subjects 01 and 02, at different speeds) and a
// weights file whose info says it trained on subject 01 there.
struct TrainedOnAFolder {
  test::ScratchDir dir;
  std::filesystem::path data = dir / "data", weights = dir / "model.safetensors", cache = dir / "cache";
  TrainedOnAFolder() {
    ensure_directory(data);
    write_walk("01_01", 200, 1.2);
    write_walk("02_01", 200, 2.5);
    SafeTensors st;
    st.tensors["w"] = StTensor{"F32", {1}, std::vector<uint8_t>(4, 0)};
    st.metadata["info"] = nlohmann::json{{"data", data.string()}, {"subjects", {{"train", {"01"}}}}}.dump();
    write_safetensors(weights, st);
  }
  void write_walk(const std::string& name, int frames, double speed) const {
    JointMotion m = test::walking_motion(frames, speed);
    write_motion_npz(data / (name + ".npz"), m, compute_features(m));
  }
  ControlRange range(const std::filesystem::path& with_cache) const {
    ControlRange r;
    std::string why;
    EXPECT_TRUE(trained_control_range(weights, {}, r, why, with_cache)) << why;
    return r;
  }
  std::filesystem::path cache_file() const { return control_range_cache_file(cache, data, {"01"}, {}); }
};

void expect_same(const ControlRange& a, const ControlRange& b) {
  EXPECT_EQ(a.lo.sideways, b.lo.sideways);
  EXPECT_EQ(a.lo.forward, b.lo.forward);
  EXPECT_EQ(a.lo.turn, b.lo.turn);
  EXPECT_EQ(a.hi.sideways, b.hi.sideways);
  EXPECT_EQ(a.hi.forward, b.hi.forward);
  EXPECT_EQ(a.hi.turn, b.hi.turn);
}

}  // namespace

TEST(ControlRange, TheCacheGivesBackTheRangeTheClipsGiveToTheLastBit) {
  TrainedOnAFolder t;
  const ControlRange uncached = t.range({});
  EXPECT_NEAR(uncached.hi.forward, 1.2, 0.1) << "subject 01 walks at 1.2 m/s; 02's 2.5 m/s is not its training";
  EXPECT_FALSE(std::filesystem::exists(t.cache_file()));
  expect_same(t.range(t.cache), uncached);  // computed, then kept
  ASSERT_TRUE(std::filesystem::exists(t.cache_file()));
  expect_same(t.range(t.cache), uncached);  // read back
}

TEST(ControlRange, TheCacheIsReadAndMissesWhenTheDataOrTheSubjectsChange) {
  TrainedOnAFolder t;
  const ControlRange truth = t.range(t.cache);
  // A planted value comes back: the second call read the file, not the clips.
  nlohmann::json j = nlohmann::json::parse(read_file(t.cache_file()));
  j["hi"][1] = 9.5;
  write_file_atomic(t.cache_file(), j.dump());
  EXPECT_EQ(t.range(t.cache).hi.forward, 9.5);
  // Another training subject is another key.
  EXPECT_NE(control_range_cache_file(t.cache, t.data, {"02"}, {}), t.cache_file());
  DatasetOptions strict;
  strict.skip_unreadable = false;
  EXPECT_NE(control_range_cache_file(t.cache, t.data, {"01"}, strict), t.cache_file());
  // A clip rewritten (another length, so another size) is another key: the range is read from the clips again.
  const std::filesystem::path before = t.cache_file();
  t.write_walk("01_01", 260, 1.2);
  EXPECT_NE(t.cache_file(), before);
  const ControlRange again = t.range(t.cache);
  EXPECT_NE(again.hi.forward, 9.5);
  EXPECT_NEAR(again.hi.forward, truth.hi.forward, 0.05);
}

TEST(ControlRange, ADamagedOrUnwritableCacheIsPassedOver) {
  TrainedOnAFolder t;
  const ControlRange truth = t.range({});
  write_file_atomic(t.cache_file(), "{\"format\": \"strider control range, format 1\", \"lo\": [0, 0");
  expect_same(t.range(t.cache), truth);
  EXPECT_NO_THROW(nlohmann::json::parse(read_file(t.cache_file()))) << "the damaged file was replaced";
  write_file_atomic(t.cache_file(), R"({"format": "strider control range, format 1", "lo": [0, 0, "x"], "hi": [1, 1, 1]})");
  expect_same(t.range(t.cache), truth);
  // A cache "folder" that is a file: nothing can be written under it, and the range still comes.
  const std::filesystem::path blocked = t.dir.write("not-a-folder", "x");
  expect_same(t.range(blocked), truth);
}

// A header that records its training data in the wrong form is a broken
// file: a located input error naming the key, not an internal one.
TEST(ControlRange, AWronglyTypedTrainingRecordNamesItsKey) {
  TrainedOnAFolder t;
  auto message_for = [&](const nlohmann::json& info) {
    SafeTensors st;
    st.tensors["w"] = StTensor{"F32", {1}, std::vector<uint8_t>(4, 0)};
    st.metadata["info"] = info.dump();
    write_safetensors(t.weights, st);
    ControlRange r;
    std::string why;
    try {
      trained_control_range(t.weights, {}, r, why);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return "no error; why: " + why;
  };
  std::string m = message_for({{"data", 3}, {"subjects", {{"train", {"01"}}}}});
  EXPECT_NE(m.find("model.safetensors: __metadata__.info.data: expected the training data's path"), std::string::npos) << m;
  m = message_for({{"data", t.data.string()}, {"subjects", {{"train", {1, 2}}}}});
  EXPECT_NE(m.find("__metadata__.info.subjects.train: expected subject names (strings), found 1"), std::string::npos) << m;
  m = message_for({{"data", t.data.string()}, {"subjects", {{"train", "01"}}}});
  EXPECT_NE(m.find("__metadata__.info.subjects.train: expected an array"), std::string::npos) << m;
  m = message_for({{"command", "older files record no data"}});
  EXPECT_NE(m.find("no error; why: "), std::string::npos) << "no record is no range, not an error: " << m;
}

// A model trained on a dataset description: its qualified training groups
// give the range the clips of those groups give, cached like a folder's.
TEST(ControlRange, ADescriptionAsTrainingDataGivesItsGroupsRange) {
  TrainedOnAFolder t;
  const auto desc = t.dir.write("data.toml", "[[source]]\nname = \"lab\"\nfolder = \"data\"\ntest = [\"02\"]\n");
  SafeTensors st;
  st.tensors["w"] = StTensor{"F32", {1}, std::vector<uint8_t>(4, 0)};
  st.metadata["info"] = nlohmann::json{{"data", desc.string()}, {"subjects", {{"train", {"lab:01"}}}}}.dump();
  write_safetensors(t.weights, st);
  const ControlRange folder_range = [&] {
    TrainedOnAFolder plain;
    return plain.range({});
  }();
  const ControlRange from_description = t.range(t.cache);
  expect_same(from_description, folder_range);  // subject 01's walk either way
  EXPECT_TRUE(std::filesystem::exists(control_range_cache_file(t.cache, desc, {"lab:01"}, {})));
  expect_same(t.range(t.cache), from_description);  // and read back from the cache
}
