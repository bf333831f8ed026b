// The process's one thread pool (DESIGN.md "Threads and state"): every
// parallel loop in strider runs on TBB's scheduler, the one Embree already
// brings, so there are never two pools competing for the same cores. On a
// shared node two pools spin against each other and against the
// neighbours' work: OpenMP's busy-waiting made a 1 s export take 8–67 s
// beside four busy processes (issue 14).
//
// Its size is set once, from `--threads` / STRIDER_THREADS, or else the CPUs
// this process may use: the affinity mask (taskset, Slurm's cpu binding) and
// the cgroup CPU quota (Kubernetes limits, Slurm's cgroup plugin), whichever
// is smaller.
//
// Results never depend on the thread count: parallel_for cuts [0, n) into
// chunks of a fixed grain whatever the pool's size, and every caller's
// result is a function of its chunk alone (disjoint outputs, or partial
// results combined in chunk order).
#pragma once
#include <functional>
#include <string>

namespace strider {

// CPUs this process may run on: the affinity mask, capped by the cgroup
// (v2 cpu.max or v1 cfs quota) of this process and its parents; at least 1.
int usable_cpus();

// The pool's size: the last set_thread_count, else STRIDER_THREADS, else
// usable_cpus(). A STRIDER_THREADS that is not a whole number ≥ 1 is an
// InputError naming the variable.
int thread_count();
// Sizes the pool for the rest of the process (n ≥ 1; 0 goes back to the
// default above). Call it before parallel work starts, or between stages.
void set_thread_count(int n);

// How long a loop's chunks run between the joins around it. Short: well
// under a millisecond (matrix products, per-row network loops, hundreds of
// joins per synthesis). On a machine whose CPUs are contended, a join waits
// for whichever worker the kernel has just preempted, for a whole time
// slice; loops of short chunks then run serially on the caller instead
// (measured, docs/threads.md), which changes no result. Loops of
// either kind also go serial for a while after one of them lost to its join
// (join_lost below); each kind is judged on its own loops.
enum class Chunks { Long, Short };

// Calls body(begin, end) for the chunks [k·grain, min(n, (k+1)·grain)) of
// [0, n), concurrently on the pool; returns when all are done. Nested calls
// run on the same pool. grain < 1 counts as 1.
void parallel_for(long n, long grain, const std::function<void(long begin, long end)>& body, Chunks chunks = Chunks::Long);

// Whether a parallel loop lost to its join: it held `lanes` threads for
// `wall_ns` (over 1 ms), and its chunks' run times summed to under half of
// wall × lanes (with 2 lanes: under the wall time, so serial would have been
// faster). parallel_for then runs the loops of that kind (Chunks) serially
// for 50 ms and tries threads again; a preempted worker makes a join wait a
// whole time slice, and this sees it at the first loop it delays.
bool join_lost(double wall_ns, double work_ns, long lanes);

// Whether the calling thread waits for a CPU: over the last ≥ 50 ms, more
// than a quarter of the time it was runnable went waiting on a run queue
// (Linux's /proc/thread-self/schedstat). False where that file is missing.
bool cpus_contended();
// The wait share from two schedstat readings ("RUN_NS WAIT_NS SLICES"):
// the contention test above, apart from the clock and the file.
bool contended_between(const std::string& earlier, const std::string& later);

// The CPU quota, in whole CPUs rounded up, that the cgroups named in
// `proc_self_cgroup` (the text of /proc/self/cgroup) set under the cgroup
// file system mounted at `root` (/sys/fs/cgroup): v2's cpu.max ("QUOTA
// PERIOD" or "max PERIOD") and v1's cpu.cfs_quota_us / cpu.cfs_period_us,
// the smallest along each path up to the root; 0 when none is set.
int cgroup_cpu_quota(const std::string& proc_self_cgroup, const std::string& root);

// "N threads (affinity A, cgroup quota Q)" for logs and benchmarks.
std::string describe_threads();

}  // namespace strider
