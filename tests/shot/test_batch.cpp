// The batch runner: manifests, deterministic shards that together equal the
// unsharded batch, skipping up-to-date shots, the index, and its errors.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <map>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "shot/batch.h"
#include "shot/shot_sidecar.h"
#include "shot_fixtures.h"
#include "test_support.h"

using namespace strider;

namespace {

// Every output file under `root` (relative path → bytes), leaving out what
// legitimately differs between runs: shot.json (timings) and the index.
std::map<std::string, std::string> outputs_of(const std::filesystem::path& root) {
  std::map<std::string, std::string> out;
  for (auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::string rel = std::filesystem::relative(e.path(), root).string();
    std::string name = e.path().filename().string();
    if (name == "shot.json" || name == "index.html" || name == "index.csv") continue;
    out[rel] = read_file(e.path());
  }
  return out;
}

// The same output files with the same bytes under both roots; returns how
// many there are.
size_t expect_same_outputs(const std::filesystem::path& want_root, const std::filesystem::path& got_root) {
  auto want = outputs_of(want_root), got = outputs_of(got_root);
  EXPECT_EQ(want.size(), got.size()) << got_root;
  for (auto& [path, bytes] : want) EXPECT_TRUE(got.count(path) && got[path] == bytes) << path << " under " << got_root;
  return want.size();
}

void write_batch(const test::ScratchDir& dir) {
  test::write_walks(dir);
  for (const char* name : {"a", "b", "c"}) {
    std::string text = test::tiny_shot(name);
    for (size_t p; (p = text.find("\"walk_")) != std::string::npos;) text.replace(p, 1, "\"../");
    dir.write(std::string("shots/") + name + ".toml", text);
  }
  dir.write("batch.toml", "[[shot]]\nfile = \"shots/b.toml\"\n[[shot]]\nglob = \"shots/*.toml\"\n");
}

}  // namespace

TEST(Batch, ManifestOrderGlobsSortedNoRepeats) {
  test::ScratchDir dir;
  write_batch(dir);
  auto shots = manifest_shots(dir / "batch.toml");
  ASSERT_EQ(shots.size(), 3u);
  EXPECT_EQ(shots[0].filename(), "b.toml");
  EXPECT_EQ(shots[1].filename(), "a.toml");
  EXPECT_EQ(shots[2].filename(), "c.toml");
  auto one = shard_slice(shots, {1, 2}), two = shard_slice(shots, {2, 2});
  ASSERT_EQ(one.size(), 2u);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(one[0].filename(), "b.toml");
  EXPECT_EQ(one[1].filename(), "c.toml");
  EXPECT_EQ(two[0].filename(), "a.toml");
}

TEST(Batch, ShardsTogetherEqualTheUnshardedBatch) {
  test::ScratchDir dir;
  write_batch(dir);
  BatchOptions whole;
  whole.out_root = dir / "whole";
  BatchReport w = run_batch(dir / "batch.toml", whole);
  EXPECT_EQ(w.rendered, 3);
  BatchOptions s1 = whole, s2 = whole;
  s1.out_root = s2.out_root = dir / "sharded";
  s1.shard = {1, 2};
  s2.shard = {2, 2};
  s2.jobs = 2;
  BatchReport r1 = run_batch(dir / "batch.toml", s1);
  BatchReport r2 = run_batch(dir / "batch.toml", s2);
  EXPECT_EQ(r1.rendered + r2.rendered, 3);
  EXPECT_EQ(r1.in_other_shards, 1);
  EXPECT_GT(expect_same_outputs(dir / "whole", dir / "sharded"), 30u);
  for (const char* shot : {"a", "b", "c"})
    EXPECT_EQ(recorded_input_hash(dir / "whole" / shot / "shot.json"), recorded_input_hash(dir / "sharded" / shot / "shot.json"));
  // The last shard's index lists every shot.
  std::string csv = read_file(dir / "sharded" / "index.csv");
  for (const char* shot : {"\na,", "\nb,", "\nc,"}) EXPECT_NE(csv.find(shot), std::string::npos) << csv;
  EXPECT_NE(read_file(dir / "sharded" / "index.html").find("b/strip.png"), std::string::npos);
}

// Issue 16: two `strider batch --shard` processes started at once on one
// output root, as a Slurm array runs them, give the unsharded bytes and an
// index that lists every shot, whichever finishes last.
TEST(Batch, ShardProcessesRunningAtOnceGiveTheWholeBatch) {
  test::ScratchDir dir;
  write_batch(dir);
  BatchOptions whole;
  whole.out_root = dir / "whole";
  ASSERT_EQ(run_batch(dir / "batch.toml", whole).rendered, 3);
  for (int round = 0; round < 2; ++round) {
    const std::filesystem::path root = dir / ("sharded" + std::to_string(round));
    auto shard = [&](int i) {
      std::string out;
      int rc =
          test::run_strider("batch -q " + (dir / "batch.toml").string() + " --shard " + std::to_string(i) + "/2 -o " + root.string(), &out);
      return std::make_pair(rc, out);
    };
    auto one = std::async(std::launch::async, shard, 1), two = std::async(std::launch::async, shard, 2);
    auto [rc1, out1] = one.get();
    auto [rc2, out2] = two.get();
    ASSERT_EQ(rc1, 0) << out1;
    ASSERT_EQ(rc2, 0) << out2;
    expect_same_outputs(dir / "whole", root);
    std::string csv = read_file(root / "index.csv");
    for (const char* shot : {"\na,", "\nb,", "\nc,"}) EXPECT_NE(csv.find(shot), std::string::npos) << "round " << round << ":\n" << csv;
  }
}

// The index is written under a lock on OUT_ROOT/.index.lock: while another
// process holds it, the writer waits, and then sees what that process wrote.
TEST(Batch, IndexWaitsForTheLockAndThenSeesEveryShot) {
  test::ScratchDir dir;
  write_batch(dir);
  BatchOptions o;
  o.out_root = dir / "out";
  o.shard = {1, 2};  // b and c
  run_batch(dir / "batch.toml", o);
  BatchOptions other = o;
  other.out_root = dir / "staging";
  other.shard = {2, 2};  // a
  run_batch(dir / "batch.toml", other);
  std::future<std::filesystem::path> index;
  {
    FileLock held(dir / "out" / ".index.lock");
    index = std::async(std::launch::async, [&] { return write_batch_index(dir / "out"); });
    EXPECT_EQ(index.wait_for(std::chrono::milliseconds(300)), std::future_status::timeout) << "the index did not wait for the lock";
    // Meanwhile the other shard's shot lands.
    std::filesystem::copy(dir / "staging" / "a", dir / "out" / "a", std::filesystem::copy_options::recursive);
  }
  index.get();
  std::string csv = read_file(dir / "out" / "index.csv");
  for (const char* shot : {"\na,", "\nb,", "\nc,"}) EXPECT_NE(csv.find(shot), std::string::npos) << csv;
}

TEST(Batch, ShippedScenesShardedEqualUnsharded) {
  // The shipped scenes (every scene in scenes/, the three synthesizers and
  // the replays' ground truth), at a few pixels and frames; two of them in
  // the sanitized build.
  if (test::cmu_dir().empty()) GTEST_SKIP() << "no ../shared/mocap/cmu (motion matching and the replays need it)";
  test::ScratchDir dir;
  const std::filesystem::path shipped = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "scenes" / "batches" / "shipped.toml";
  std::filesystem::path manifest = shipped;
  if (test::kSanitized) {
    // Two of the shipped shots, one per shard, through the same batch: the
    // demo (the TransformerAE, ConvAE and motion matching) and a replay with
    // its ground truth.
    std::string part;
    for (const auto& shot : manifest_shots(shipped, nullptr, true)) {
      const std::string name = shot.stem().string();
      if (name == "demo" || name == "replay_16_15") part += "[[shot]]\nfile = \"" + shot.string() + "\"\n";
    }
    manifest = dir.write("shipped_part.toml", part);
    ASSERT_EQ(manifest_shots(manifest, nullptr, true).size(), 2u) << part;
  }
  BatchOptions o;
  o.overrides.width = 32, o.overrides.height = 18, o.overrides.spp = 1, o.overrides.fps = 5, o.overrides.seconds = 0.4;
  o.out_root = dir / "whole";
  o.allow_outside = true;  // its glob is ../*.toml, and the tests run in the build folder, not the repository's root
  BatchReport whole = run_batch(manifest, o);
  EXPECT_EQ(whole.rendered, int(manifest_shots(manifest, nullptr, true).size()));
  o.out_root = dir / "sharded";
  o.shard = {1, 2};
  BatchReport one = run_batch(manifest, o);
  o.shard = {2, 2};
  BatchReport two = run_batch(manifest, o);
  EXPECT_EQ(one.rendered + two.rendered, whole.rendered);
  expect_same_outputs(dir / "whole", dir / "sharded");
}

TEST(Batch, SkipsUpToDateShotsAndRedoesChangedOnes) {
  test::ScratchDir dir;
  write_batch(dir);
  BatchOptions o;
  o.out_root = dir / "out";
  EXPECT_EQ(run_batch(dir / "batch.toml", o).rendered, 3);
  BatchReport again = run_batch(dir / "batch.toml", o);
  EXPECT_EQ(again.rendered, 0);
  EXPECT_EQ(again.skipped, 3);
  dir.write("shots/a.toml", read_file(dir / "shots" / "a.toml") + "# changed\n");
  BatchReport changed = run_batch(dir / "batch.toml", o);
  EXPECT_EQ(changed.rendered, 1);
  EXPECT_EQ(changed.skipped, 2);
  o.overrides.spp = 2;  // settings are inputs too
  EXPECT_EQ(run_batch(dir / "batch.toml", o).rendered, 3);
  o.force = true;
  EXPECT_EQ(run_batch(dir / "batch.toml", o).rendered, 3);
}

TEST(Batch, Errors) {
  EXPECT_THROW(parse_shard("3/2"), InputError);
  EXPECT_THROW(parse_shard("0/2"), InputError);
  EXPECT_THROW(parse_shard("1-2"), InputError);
  EXPECT_EQ(parse_shard("2/3").index, 2);
  test::ScratchDir dir;
  write_batch(dir);
  auto message = [&](const std::string& manifest) {
    try {
      manifest_shots(dir.write("m.toml", manifest));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("[[shot]]\nglob = \"shots/*.txt\"\n").find("m.toml:1: shot[0].glob: matches no file"), std::string::npos);
  EXPECT_NE(message("[[shot]]\nfile = \"nope.toml\"\n").find("shot[0].file: no such shot file"), std::string::npos);
  EXPECT_NE(message("[[shot]]\nfile = \"a\"\nglob = \"b\"\n").find("exactly one of"), std::string::npos);
  EXPECT_NE(message("jobs = 2\n").find("m.toml:1: jobs: unknown key"), std::string::npos);
  // Two shots with one name would overwrite each other's outputs. With
  // fail_fast nothing renders; without it the others do, and the batch still
  // fails naming the bad one (issue 17: it used to stop at the first).
  dir.write("shots/d.toml", read_file(dir / "shots" / "a.toml"));
  const auto dup = dir.write("dup.toml", "[[shot]]\nglob = \"shots/*.toml\"\n");
  for (bool fail_fast : {true, false}) {
    BatchOptions o;
    o.out_root = dir / (fail_fast ? "fast" : "all");
    o.fail_fast = fail_fast;
    try {
      run_batch(dup, o);
      ADD_FAILURE() << "expected an error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("d.toml: shot.name: 'a' is also the name of"), std::string::npos) << e.what();
    }
    EXPECT_EQ(std::filesystem::exists(o.out_root / "a" / "shot.json"), !fail_fast) << "fail_fast " << fail_fast;
  }
}

// index.csv quotes its text fields (RFC 4180): a shot named "a, b" stays one
// column; a name with a line break is refused where it is written.
TEST(Batch, IndexCsvQuotesNamesAndLineBreaksAreRefused) {
  test::ScratchDir dir;
  test::write_walks(dir);
  std::string text = test::tiny_shot("a, \"b\"");
  for (size_t p; (p = text.find("\"walk_")) != std::string::npos;) text.replace(p, 1, "\"../");
  const std::string quoted = "name = \"a, \"b\"\"";
  text.replace(text.find(quoted), quoted.size(), "name = 'a, \"b\"'");  // a TOML literal string
  dir.write("shots/q.toml", text);
  dir.write("batch.toml", "out = \"out\"\n[[shot]]\nfile = \"shots/q.toml\"\n");
  BatchOptions o;
  o.out_root = dir / "out";
  run_batch(dir / "batch.toml", o);
  const std::string csv = read_file(dir / "out" / "index.csv");
  EXPECT_NE(csv.find("\n\"a, \"\"b\"\"\","), std::string::npos) << csv;
  std::string bad = test::tiny_shot("x");
  bad.replace(bad.find("name = \"x\""), 10, "name = \"x\\ny\"");
  try {
    read_shot(dir.write("bad.toml", bad));
    FAIL() << "a shot name with a line break was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shot.name: expected a plain folder name"), std::string::npos) << e.what();
  }
}

// Containment (issue 13): a manifest's paths stay in its folder or the
// working folder unless the user says otherwise; globs skip hidden files.
TEST(Batch, ManifestPathsStayInsideTheirFolder) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir / "inner" / "shots");
  dir.write("inner/shots/a.toml", test::tiny_shot("a"));
  dir.write("inner/shots/.hidden.toml", test::tiny_shot("hidden"));
  dir.write("outside.toml", test::tiny_shot("outside"));
  auto message = [&](const std::string& text, bool allow = false) {
    return test::input_error_of([&] { manifest_shots(dir.write("inner/m.toml", text), nullptr, allow); });
  };
  EXPECT_EQ(message("[[shot]]\nglob = \"shots/*.toml\"\n"), "(no error)");
  EXPECT_EQ(manifest_shots(dir / "inner" / "m.toml").size(), 1u) << "the hidden .hidden.toml is not matched by *";
  EXPECT_EQ(message("[[shot]]\nglob = \"shots/.*.toml\"\n"), "(no error)") << "a dot pattern matches it";
  EXPECT_NE(message("out = \"../../x\"\n[[shot]]\nfile = \"shots/a.toml\"\n").find("m.toml:1: out: resolves to"), std::string::npos)
      << message("out = \"../../x\"\n[[shot]]\nfile = \"shots/a.toml\"\n");
  EXPECT_NE(message("[[shot]]\nfile = \"../outside.toml\"\n").find("shot[0].file: resolves to"), std::string::npos);
  EXPECT_NE(message("[[shot]]\nglob = \"/etc/*\"\n").find("outside the manifest's folder and the working folder"), std::string::npos)
      << message("[[shot]]\nglob = \"/etc/*\"\n");
  EXPECT_NE(message("[[shot]]\nglob = \"/etc/*\"\n").find("allow_outside"), std::string::npos) << "it names the way out";
  EXPECT_EQ(message("[[shot]]\nfile = \"../outside.toml\"\n", true), "(no error)");
  // A link inside the folder that points out of it is outside too.
  std::filesystem::create_symlink(dir / "outside.toml", dir / "inner" / "shots" / "link.toml");
  EXPECT_NE(message("[[shot]]\nglob = \"shots/*.toml\"\n").find("shot[0].glob: resolves to"), std::string::npos)
      << message("[[shot]]\nglob = \"shots/*.toml\"\n");
}
