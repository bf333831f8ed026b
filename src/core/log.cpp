#include "core/log.h"

#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <utility>

namespace strider {
namespace {
std::mutex g_mutex;
bool g_quiet = false;

std::string format_seconds(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  return buf;
}

thread_local LogCapture* t_capture = nullptr;

void print_lines(const std::string& lines) {
  std::lock_guard lock(g_mutex);
  std::fputs(lines.c_str(), stderr);
}
}  // namespace

void set_quiet(bool quiet) { g_quiet = quiet; }
bool is_quiet() { return g_quiet; }

void log_info(const std::string& message) {
  if (g_quiet) return;
  if (t_capture) {
    t_capture->held_ += message + "\n";
    return;
  }
  print_lines(message + "\n");
}

void log_warn(const std::string& message) {
  if (t_capture) {
    t_capture->held_ += "warning: " + message + "\n";
    return;
  }
  print_lines("warning: " + message + "\n");
}

LogCapture::LogCapture() : outer_(t_capture) { t_capture = this; }
LogCapture::~LogCapture() {
  t_capture = outer_;
  log_held(held_);  // lines nobody took (an exception passed) are not lost
}

std::string LogCapture::take() { return std::exchange(held_, std::string()); }

void log_held(const std::string& lines) {
  if (lines.empty()) return;
  if (t_capture)
    t_capture->held_ += lines;
  else
    print_lines(lines);
}

Progress::Progress(std::string label, int64_t total, std::string unit, double line_seconds)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      line_seconds_(line_seconds),
      tty_(isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::advance(int64_t n) {
  std::lock_guard lock(g_mutex);
  done_ += n;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (tty_ ? 0.1 : line_seconds_)) {
    last_draw_ = now;
    draw(false);
  }
}

void Progress::set_status(const std::string& status) {
  std::lock_guard lock(g_mutex);
  status_ = status;
}

void Progress::finish() {
  std::lock_guard lock(g_mutex);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

// Caller holds g_mutex.
void Progress::draw(bool final_line) {
  if (g_quiet) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Short jobs stay silent: progress is for work longer than a second.
  if (final_line && elapsed < 1.0) {
    if (tty_ && done_ > 0 && std::chrono::duration<double>(last_draw_ - start_).count() > 0) std::fprintf(stderr, "\r\033[K");
    return;
  }
  if (!final_line && elapsed < 1.0) return;
  // In a log, a final line that repeats the last count says nothing new
  // (training printed "epoch 40/40" twice when its last epoch drew a line).
  if (!tty_ && final_line && drawn_ == done_) return;
  double rate = elapsed > 0 ? done_ / elapsed : 0;
  std::string eta = (rate > 0 && done_ < total_) ? " ETA " + format_seconds((total_ - done_) / rate) : "";
  char line[384];
  std::snprintf(line, sizeof line, "%s %lld/%lld %s (%.1f/s, %s)%s%s%s", label_.c_str(), (long long)done_, (long long)total_, unit_.c_str(),
                rate, format_seconds(elapsed).c_str(), final_line ? "" : eta.c_str(), status_.empty() ? "" : "  ", status_.c_str());
  if (tty_)
    std::fprintf(stderr, "\r\033[K%s%s", line, final_line ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line);
  drawn_ = done_;
  std::fflush(stderr);
}

}  // namespace strider
