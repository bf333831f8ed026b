// Videos from numbered PNG frames through ffmpeg, run without a shell
// (fork and execv with an argument vector: no quoting, no injection), and
// killed with strider if strider dies first. MP4 is
// H.264 in yuv420p with +faststart, which every player and browser opens;
// GIF uses a per-clip palette (palettegen/paletteuse). Written to a
// temporary name and renamed into place; on failure the error carries the
// end of ffmpeg's log.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace strider {

struct VideoOptions {
  double fps = 30;
  int crf = 20;         // H.264 quality (lower is better; 18-23 is visually lossless to good)
  int gif_width = 0;    // 0: the frames' width
  double gif_fps = 0;   // 0: the video's fps, at most 15
};

// `frame_pattern` is a printf-style path such as "dir/frame_%05d.png"
// starting at frame 0. The format follows `out`'s extension: .mp4 or .gif.
void encode_video(const std::string& frame_pattern, const std::filesystem::path& out, const VideoOptions& options = {});

// `name` looked up on PATH (a name with a '/' is taken as it is), or empty.
std::filesystem::path find_program(const std::string& name);
// ffmpeg on PATH (what encode_video runs), or empty.
std::filesystem::path find_ffmpeg();

// Runs `argv` (argv[0] looked up on PATH) without a shell, its output to
// `log`; returns the exit status (127 when it cannot start). The child gets
// SIGKILL if strider dies while it runs (PR_SET_PDEATHSIG), and stays in
// strider's process group, so `kill -- -PGID` and Ctrl-C reach both.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& log);

}  // namespace strider
