#include "compose/video.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <sstream>

#include "core/error.h"
#include "core/files.h"

namespace strider {

std::filesystem::path find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name) : std::filesystem::path();
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::filesystem::path p = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

std::filesystem::path find_ffmpeg() { return find_program("ffmpeg"); }

int run_program(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  const std::filesystem::path program = find_program(argv.at(0));
  if (program.empty()) return 127;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Everything the child needs is made before fork: a forked copy of a
  // threaded process may only call async-signal-safe functions until exec.
  const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const pid_t parent = getpid();
  const pid_t pid = in < 0 || out < 0 ? -1 : fork();
  if (pid == 0) {
    // The child dies with strider, so a killed render leaves no ffmpeg
    // behind (issue 13). The signal comes when the spawning thread ends; it
    // waits for the child below, so that is when strider itself dies.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // strider died before prctl took effect
    dup2(in, 0);
    dup2(out, 1);
    dup2(out, 2);
    execv(program.c_str(), args.data());
    _exit(127);
  }
  if (in >= 0) close(in);
  if (out >= 0) close(out);
  if (pid < 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

namespace {

std::string log_tail(const std::filesystem::path& log, size_t chars = 600) {
  std::error_code ec;
  if (!std::filesystem::exists(log, ec)) return "";
  std::string text = read_file(log);
  return text.size() > chars ? "..." + text.substr(text.size() - chars) : text;
}

}  // namespace

void encode_video(const std::string& pattern, const std::filesystem::path& out, const VideoOptions& o) {
  std::string ext = out.extension().string();
  if (ext != ".mp4" && ext != ".gif") fail({out.string()}, "expected a .mp4 or .gif video name");
  std::filesystem::path ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    fail({out.string()}, "ffmpeg is not on PATH (Debian: apt-get install ffmpeg); the PNG frames are written, the video is not");
  if (!(o.fps > 0 && o.fps <= 240)) fail({out.string(), 0, "fps"}, "expected a frame rate in (0, 240]");
  AtomicOutput target(out);
  std::filesystem::path log = target.temp().string() + ".log";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", o.fps);
  std::vector<std::string> argv = {ffmpeg.string(), "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-framerate", rate, "-start_number", "0", "-i", pattern};
  if (ext == ".mp4") {
    // yuv420p needs even sizes: pad by one pixel when a frame is odd.
    argv.insert(argv.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium", "-crf",
                             std::to_string(o.crf), "-pix_fmt", "yuv420p", "-movflags", "+faststart"});
  } else {
    double gif_fps = o.gif_fps > 0 ? o.gif_fps : std::min(o.fps, 15.0);
    char filter[256];
    std::snprintf(filter, sizeof filter,
                  "fps=%g%s,split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=3",
                  gif_fps, o.gif_width > 0 ? (",scale=" + std::to_string(o.gif_width) + ":-1:flags=lanczos").c_str() : "");
    argv.insert(argv.end(), {"-vf", filter, "-loop", "0"});
  }
  argv.push_back(target.temp().string());
  int rc = run_program(argv, log);
  if (rc != 0) {
    std::string tail = log_tail(log);
    std::filesystem::remove(log);
    fail({out.string()}, "ffmpeg failed (exit " + std::to_string(rc) + "): " + tail);
  }
  std::filesystem::remove(log);
  target.commit();
}

}  // namespace strider
