#include "core/parallel.h"

#include <sched.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/error.h"

namespace strider {
namespace {

std::atomic<int> g_threads{0};  // 0: not decided yet
std::mutex g_pool_mutex;
std::unique_ptr<tbb::global_control> g_pool;  // caps TBB at g_threads
std::atomic<int> g_pool_size{0};

std::string read_first_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  if (in) std::getline(in, line);
  return line;
}

// Whole CPUs of quota/period, rounded up; 0 for "no limit" or garbage.
int quota_cpus(double quota, double period) {
  if (!(quota > 0) || !(period > 0)) return 0;
  return std::max(1, int(std::ceil(quota / period - 1e-9)));
}

int affinity_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  return std::max(1, CPU_COUNT(&set));
}

int threads_from_environment() {
  const char* v = std::getenv("STRIDER_THREADS");
  if (!v || !*v) return 0;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v, &end, 10);
  if (errno || *end != '\0' || n < 1 || n > 4096)
    fail(Where{"", 0, "STRIDER_THREADS"}, "expected a whole number of threads ≥ 1, found '" + std::string(v) + "'");
  return int(n);
}

void apply_pool_size(int n) {
  std::lock_guard<std::mutex> lock(g_pool_mutex);
  if (g_pool_size.load() == n) return;
  g_pool.reset();
  g_pool = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(n));
  g_pool_size = n;
}

}  // namespace

int cgroup_cpu_quota(const std::string& proc_self_cgroup, const std::string& root) {
  namespace fs = std::filesystem;
  int best = 0;
  auto take = [&](int cpus) {
    if (cpus > 0 && (best == 0 || cpus < best)) best = cpus;
  };
  std::istringstream lines(proc_self_cgroup);
  std::string line;
  while (std::getline(lines, line)) {
    // "ID:CONTROLLERS:PATH"; v2 has ID 0 and no controllers.
    const size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    fs::path path = fs::path(line.substr(b + 1)).relative_path();
    std::vector<fs::path> mounts;
    if (controllers.empty()) {
      mounts = {fs::path(root), fs::path(root) / "unified"};
    } else {
      std::istringstream names(controllers);
      std::string name;
      bool cpu = false;
      while (std::getline(names, name, ',')) cpu |= name == "cpu";
      if (!cpu) continue;
      mounts = {fs::path(root) / "cpu", fs::path(root) / controllers, fs::path(root) / "cpu,cpuacct"};
    }
    for (const fs::path& mount : mounts)
      for (fs::path p = path;; p = p.parent_path()) {
        const fs::path dir = mount / p;
        if (controllers.empty()) {
          std::istringstream max(read_first_line(dir / "cpu.max"));
          std::string quota;
          double period = 0;
          if (max >> quota >> period && quota != "max") take(quota_cpus(std::atof(quota.c_str()), period));
        } else {
          const std::string q = read_first_line(dir / "cpu.cfs_quota_us"), t = read_first_line(dir / "cpu.cfs_period_us");
          if (!q.empty() && !t.empty()) take(quota_cpus(std::atof(q.c_str()), std::atof(t.c_str())));
        }
        if (p.empty() || p == p.parent_path()) break;
      }
  }
  return best;
}

namespace {

// The quota of this process's own cgroups (0: none).
int own_cgroup_quota() {
  std::ifstream in("/proc/self/cgroup");
  std::stringstream text;
  text << in.rdbuf();
  return cgroup_cpu_quota(text.str(), "/sys/fs/cgroup");
}

}  // namespace

int usable_cpus() {
  const int quota = own_cgroup_quota(), affinity = affinity_cpus();
  return quota > 0 ? std::min(quota, affinity) : affinity;
}

int thread_count() {
  int n = g_threads.load();
  if (n > 0) return n;
  n = threads_from_environment();
  if (n == 0) n = usable_cpus();
  int expected = 0;
  g_threads.compare_exchange_strong(expected, n);
  return g_threads.load();
}

void set_thread_count(int n) {
  g_threads = std::max(0, n);
  apply_pool_size(thread_count());
}

namespace {

bool read_schedstat(uint64_t& run, uint64_t& wait) {
  std::ifstream in("/proc/thread-self/schedstat");
  return bool(in >> run >> wait);
}

// More than a quarter of the runnable time spent waiting on a run queue.
bool waited_too_long(double run_ns, double wait_ns) { return run_ns + wait_ns > 0 && wait_ns > 0.25 * (run_ns + wait_ns); }

}  // namespace

bool contended_between(const std::string& earlier, const std::string& later) {
  uint64_t r0 = 0, w0 = 0, r1 = 0, w1 = 0;
  std::istringstream a(earlier), b(later);
  if (!(a >> r0 >> w0) || !(b >> r1 >> w1) || r1 < r0 || w1 < w0) return false;
  return waited_too_long(double(r1 - r0), double(w1 - w0));
}

bool cpus_contended() {
  // Sampled per thread at most every 50 ms: one small file read, so the
  // answer costs nothing next to the loops that ask.
  struct Sample {
    bool readable = true, contended = false, started = false;
    uint64_t run = 0, wait = 0;
    std::chrono::steady_clock::time_point at;
  };
  thread_local Sample s;
  const auto now = std::chrono::steady_clock::now();
  if (!s.readable || (s.started && now - s.at < std::chrono::milliseconds(50))) return s.contended;
  uint64_t run = 0, wait = 0;
  if (!read_schedstat(run, wait)) {
    s.readable = false;
    return s.contended = false;
  }
  // A window in which the thread hardly asked for a CPU says nothing: keep the last answer.
  if (s.started && (run - s.run) + (wait - s.wait) > 5'000'000) s.contended = waited_too_long(double(run - s.run), double(wait - s.wait));
  s.started = true;
  s.run = run;
  s.wait = wait;
  s.at = now;
  return s.contended;
}

bool join_lost(double wall_ns, double work_ns, long lanes) {
  constexpr double kNoticeNs = 1e6;  // a join under 1 ms cannot have waited out a time slice
  return wall_ns > kNoticeNs && work_ns < 0.5 * wall_ns * double(lanes);
}

namespace {

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Per kind of loop (Chunks), the time until which its loops run serially:
// set when a parallel loop of that kind took longer than its chunks' work
// summed, the sign of a join that waited on a preempted worker. Timing the
// join sees that at once, where the schedstat sample of cpus_contended needs
// 50 ms of the calling thread's own waiting; short stages end before it.
// A nested loop (a product inside a group of windows) whose caller ran other
// outer tasks while it waited counts them in its wall time and can be judged
// lost; its kind then runs serially inside outer tasks that hold every
// thread already, which costs nothing (the quiet times did not move).
std::atomic<int64_t> g_serial_until_ns[2] = {0, 0};
constexpr int64_t kSerialSpanNs = 50'000'000;  // then try threads again

bool serial_for_now(Chunks kind) {
  return steady_ns() < g_serial_until_ns[int(kind)].load(std::memory_order_relaxed) || (kind == Chunks::Short && cpus_contended());
}

void judge_join(Chunks kind, int64_t wall_ns, int64_t work_ns, long lanes) {
  if (join_lost(double(wall_ns), double(work_ns), lanes))
    g_serial_until_ns[int(kind)].store(steady_ns() + kSerialSpanNs, std::memory_order_relaxed);
}

}  // namespace

void parallel_for(long n, long grain, const std::function<void(long, long)>& body, Chunks kind) {
  if (n <= 0) return;
  grain = std::max(1L, grain);
  const long chunks = (n + grain - 1) / grain;
  const int threads = thread_count();
  if (chunks == 1 || threads == 1 || serial_for_now(kind)) {
    for (long k = 0; k < chunks; ++k) body(k * grain, std::min(n, (k + 1) * grain));
    return;
  }
  if (g_pool_size.load() != threads) apply_pool_size(threads);
  std::atomic<int64_t> work_ns{0};
  const int64_t t0 = steady_ns();
  // One task per chunk (simple_partitioner, grain 1): which rows share a
  // chunk never depends on how many threads take them.
  tbb::parallel_for(
      tbb::blocked_range<long>(0, chunks, 1),
      [&](const tbb::blocked_range<long>& r) {
        const int64_t c0 = steady_ns();
        for (long k = r.begin(); k < r.end(); ++k) body(k * grain, std::min(n, (k + 1) * grain));
        work_ns.fetch_add(steady_ns() - c0, std::memory_order_relaxed);
      },
      tbb::simple_partitioner());
  judge_join(kind, steady_ns() - t0, work_ns.load(), std::min<long>(threads, chunks));
}

std::string describe_threads() {
  const int quota = own_cgroup_quota();
  return std::to_string(thread_count()) + " threads (affinity " + std::to_string(affinity_cpus()) + " CPUs, cgroup quota " +
         (quota > 0 ? std::to_string(quota) + " CPUs" : std::string("none")) + ")";
}

}  // namespace strider
