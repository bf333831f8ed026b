#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "test_support.h"

using namespace strider;

namespace {
// The pool's size for one scope; back to the default after.
struct Threads {
  explicit Threads(int n) { set_thread_count(n); }
  ~Threads() { set_thread_count(0); }
};

std::set<std::pair<long, long>> chunks_of(long n, long grain, std::vector<int>& visits) {
  std::mutex m;
  std::set<std::pair<long, long>> chunks;
  visits.assign(size_t(n), 0);
  parallel_for(n, grain, [&](long b, long e) {
    std::lock_guard<std::mutex> lock(m);
    chunks.insert({b, e});
    for (long i = b; i < e; ++i) ++visits[size_t(i)];
  });
  return chunks;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
}  // namespace

TEST(Parallel, ForVisitsEveryIndexOnceInChunksThatDoNotDependOnThreads) {
  std::vector<int> one, two;
  std::set<std::pair<long, long>> a, b;
  {
    Threads t(1);
    a = chunks_of(1000, 64, one);
  }
  {
    Threads t(2);
    b = chunks_of(1000, 64, two);
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 16u);
  EXPECT_EQ(*a.rbegin(), std::make_pair(960L, 1000L));
  for (long i = 0; i < 1000; ++i) ASSERT_EQ(one[size_t(i)], 1) << i;
  EXPECT_EQ(one, two);
  std::vector<int> none;
  EXPECT_TRUE(chunks_of(0, 8, none).empty());
}

TEST(Parallel, ErrorsInsideTheLoopReachTheCaller) {
  Threads t(2);
  EXPECT_THROW(parallel_for(100, 1,
                            [](long b, long) {
                              if (b == 37) fail("chunk 37");
                            }),
               InputError);
}

TEST(Parallel, TwoThreadsRunConcurrently) {
  Threads t(2);
  // Two chunks that each wait, up to 10 s, for the other to arrive. Run at
  // once, each sees the other; run one after the other, the first gives up
  // alone and only the second meets anyone.
  std::atomic<int> arrived{0}, met{0};
  parallel_for(2, 1, [&](long, long) {
    ++arrived;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (arrived.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    if (arrived.load() == 2) ++met;
  });
  EXPECT_EQ(met.load(), 2) << "a chunk waited 10 s alone: the two chunks ran one after the other";
  EXPECT_EQ(thread_count(), 2);
}

TEST(Parallel, ThreadCountComesFromTheVariableOrTheUsableCpus) {
  ASSERT_EQ(setenv("STRIDER_THREADS", "3", 1), 0);
  set_thread_count(0);
  EXPECT_EQ(thread_count(), 3);
  ASSERT_EQ(setenv("STRIDER_THREADS", "two", 1), 0);
  try {
    set_thread_count(0);
    FAIL() << "STRIDER_THREADS=two was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("STRIDER_THREADS"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'two'"), std::string::npos) << e.what();
  }
  unsetenv("STRIDER_THREADS");
  set_thread_count(0);
  EXPECT_EQ(thread_count(), usable_cpus());
  EXPECT_GE(usable_cpus(), 1);
  set_thread_count(5);
  EXPECT_EQ(thread_count(), 5) << "--threads wins over the default";
  set_thread_count(0);
}

TEST(Parallel, CgroupQuotasAreReadAsSlurmAndKubernetesSetThem) {
  test::ScratchDir dir;
  const std::filesystem::path root = dir.path();
  // cgroup v2: a pod limited to 1.5 CPUs under a node slice limited to 4.
  write(root / "kubepods/cpu.max", "400000 100000\n");
  write(root / "kubepods/pod1/cpu.max", "150000 100000\n");
  EXPECT_EQ(cgroup_cpu_quota("0::/kubepods/pod1\n", root.string()), 2);
  write(root / "kubepods/pod2/cpu.max", "max 100000\n");
  EXPECT_EQ(cgroup_cpu_quota("0::/kubepods/pod2\n", root.string()), 4) << "an unlimited leaf inherits its parent's limit";
  // cgroup v1: Slurm's job cgroup under the cpu controller.
  write(root / "cpu,cpuacct/slurm/job_7/cpu.cfs_quota_us", "100000\n");
  write(root / "cpu,cpuacct/slurm/job_7/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota("12:memory:/slurm/job_7\n4:cpu,cpuacct:/slurm/job_7\n", root.string()), 1);
  write(root / "cpu,cpuacct/free/cpu.cfs_quota_us", "-1\n");
  write(root / "cpu,cpuacct/free/cpu.cfs_period_us", "100000\n");
  EXPECT_EQ(cgroup_cpu_quota("4:cpu,cpuacct:/free\n", root.string()), 0);
  EXPECT_EQ(cgroup_cpu_quota("", root.string()), 0);
  EXPECT_EQ(cgroup_cpu_quota("garbage without colons\n0::/missing/dir\n", root.string()), 0);
}

// Loops of short chunks go serial when the caller waits for a CPU more than
// a quarter of the time it is runnable (schedstat: run ns, wait ns, slices).
TEST(Parallel, ContentionIsTheShareOfRunnableTimeSpentWaiting) {
  EXPECT_FALSE(contended_between("1000 0 1", "2000 0 2")) << "never waited";
  EXPECT_FALSE(contended_between("0 0 0", "1000 200 3")) << "waited 1/6 of the time";
  EXPECT_TRUE(contended_between("0 0 0", "1000 500 3")) << "waited 1/3 of the time";
  EXPECT_TRUE(contended_between("5000 7000 9", "6000 9000 12")) << "counts only what changed";
  EXPECT_FALSE(contended_between("garbage", "1000 500 3"));
  EXPECT_FALSE(contended_between("2000 0 1", "1000 500 3")) << "a counter that went back";
}

// A loop lost to its join when serial would have been faster: its chunks'
// work summed to under half of wall × lanes. Under 1 ms nothing is judged.
TEST(Parallel, AJoinLostWhenItsChunksWorkedLessThanItsWallTimeOnTwoLanes) {
  EXPECT_TRUE(join_lost(10e6, 9e6, 2)) << "10 ms of wall for 9 ms of work: serial would have taken 9";
  EXPECT_FALSE(join_lost(10e6, 11e6, 2)) << "11 ms of work in 10: threads won, if barely";
  EXPECT_FALSE(join_lost(10e6, 19e6, 2));
  EXPECT_TRUE(join_lost(10e6, 14e6, 3)) << "three lanes must beat half of 30 ms";
  EXPECT_FALSE(join_lost(0.9e6, 0.1e6, 2)) << "a join under 1 ms cannot have waited out a time slice";
  EXPECT_FALSE(join_lost(2e6, 2e6, 1)) << "one lane is serial already";
}

// Whether it goes serial or not, a loop gives the same chunks: [k·7,
// (k+1)·7) each once, on one thread and on two, of either kind.
TEST(Parallel, ShortChunksGiveTheSameResultEitherWay) {
  std::vector<long> want(1000);
  for (long i = 0; i < 1000; ++i) want[size_t(i)] = i / 7 * 7;
  for (int threads : {1, 2})
    for (Chunks kind : {Chunks::Short, Chunks::Long}) {
      set_thread_count(threads);
      std::vector<long> first(1000, -1);
      std::vector<std::atomic<int>> visits(1000);
      parallel_for(
          1000, 7,
          [&](long i0, long i1) {
            EXPECT_EQ(i1 - i0, std::min(7L, 1000 - i0)) << "chunk at " << i0;
            for (long i = i0; i < i1; ++i) first[size_t(i)] = i0, ++visits[size_t(i)];
          },
          kind);
      EXPECT_EQ(first, want) << threads << " threads, " << (kind == Chunks::Short ? "short" : "long") << " chunks";
      for (long i = 0; i < 1000; ++i) ASSERT_EQ(visits[size_t(i)].load(), 1) << "index " << i << ", " << threads << " threads";
    }
  set_thread_count(0);
}
