// Logging and progress on stderr. Progress redraws one line at most ~10 times a
// second with a rate and an ETA; when stderr is not a terminal it prints a
// line every few seconds instead, so CI logs stay readable.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace strider {

void log_info(const std::string& message);
void log_warn(const std::string& message);
// Silence info and progress output (warnings still print). Used by --quiet and tests.
void set_quiet(bool quiet);
bool is_quiet();

// Holds back what this thread logs while it lives, for work done in
// parallel whose messages should read in a fixed order: each task captures
// its own and hands the text to its caller, which passes the tasks' texts to
// log_held in task order. Captures nest (a thread that steals another task
// while it waits captures that task's lines apart). Info lines are dropped
// when quiet, as log_info would; lines not taken are logged when it ends.
// A line logged by a nested parallel loop's chunk goes to whatever the
// thread running that chunk captures: log from the task's own thread.
class LogCapture {
 public:
  LogCapture();
  ~LogCapture();
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  std::string take();  // the lines held so far, and forgets them

 private:
  friend void log_info(const std::string&);
  friend void log_warn(const std::string&);
  friend void log_held(const std::string&);
  std::string held_;
  LogCapture* outer_;
};

// Logs lines a LogCapture took, as they were first logged.
void log_held(const std::string& lines);

class Progress {
 public:
  // `line_seconds`: how often a line is printed when stderr is not a terminal.
  Progress(std::string label, int64_t total, std::string unit = "", double line_seconds = 5.0);
  ~Progress();
  void advance(int64_t n = 1);  // thread-safe
  // Text shown after the counts (e.g. "loss 0.0421"); thread-safe.
  void set_status(const std::string& status);
  void finish();

 private:
  void draw(bool final_line);
  std::string label_, unit_, status_;
  int64_t total_;
  int64_t done_ = 0;
  int64_t drawn_ = -1;  // done_ when the last line was printed (not a terminal)
  double line_seconds_;
  bool finished_ = false;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace strider
