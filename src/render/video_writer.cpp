#include "render/video_writer.h"

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace uav::render {
namespace {

// Single-quoted for /bin/sh: popen runs the command through the shell.
std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Writing to a pipe whose reader has gone raises SIGPIPE, which would kill the process. Block it
// on this thread for the write, and swallow one that became pending, so the write just fails
// with EPIPE. The process-wide disposition is left alone.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipeSet_);
    sigaddset(&pipeSet_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipeSet_, &previous_);
  }
  ~SigpipeGuard() {
    if (!wasPending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipeSet_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipeSet_;
  sigset_t previous_;
  bool wasPending_ = false;
};

}  // namespace

std::string findExecutable(const std::string& program) {
  namespace fs = std::filesystem;
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (executable(candidate)) return candidate.string();
    start = end + 1;
  }
  return "";
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, VideoOptions options)
    : width_(width), height_(height) {
  const std::string ext = lowerExtension(path);
  if (ext != ".mp4" && ext != ".gif") {
    throw std::runtime_error("VideoWriter: unsupported output " + path +
                             " (use a .mp4 or .gif file name)");
  }
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("VideoWriter: invalid frame size " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  const bool odd = (width % 2) != 0 || (height % 2) != 0;
  if (ext == ".mp4" && odd && !options.padToEven) {
    throw std::runtime_error("VideoWriter: " + path +
                             ": H.264 yuv420p needs even frame sizes, "
                             "got " +
                             std::to_string(width) + "x" + std::to_string(height) +
                             " (render at an even size or set VideoOptions::padToEven)");
  }
  if (options.fps <= 0) {
    throw std::runtime_error("VideoWriter: fps must be > 0, got " + std::to_string(options.fps));
  }
  const std::string ffmpeg = findExecutable(options.ffmpeg);
  if (ffmpeg.empty()) {
    throw std::runtime_error("VideoWriter: ffmpeg not found (looked for '" + options.ffmpeg +
                             "' in PATH); install Debian package ffmpeg");
  }

  std::string cmd = shellQuote(ffmpeg) + " -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                    std::to_string(width) + "x" + std::to_string(height) + " -r " +
                    std::to_string(options.fps) + " -i -";
  if (ext == ".mp4") {
    if (odd) cmd += " -vf " + shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:white");
    cmd += " -c:v libx264 -preset medium -crf " + std::to_string(options.crf) +
           " -pix_fmt yuv420p -movflags +faststart";
  } else {
    cmd += " -filter_complex " +
           shellQuote("[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse");
    cmd += " -loop 0";
  }
  cmd += " " + shellQuote(path);
  command_ = cmd;
  // In a session of its own, so that Ctrl-C in a terminal (SIGINT to the whole foreground
  // group) reaches uavsim only, which stops after the step and closes the video whole.
  if (::access("/usr/bin/setsid", X_OK) == 0) cmd = "exec /usr/bin/setsid " + cmd;

  pipe_ = ::popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) {
    throw std::runtime_error("VideoWriter: cannot start ffmpeg (" + cmd +
                             "): " + std::strerror(errno));
  }
}

VideoWriter::~VideoWriter() {
  close();
}

bool VideoWriter::addFrame(const Image& frame) {
  if (closed_ || pipe_ == nullptr) return false;
  if (frame.width != width_ || frame.height != height_ || !frame.valid()) {
    if (result_.error.empty()) {
      result_.error = "VideoWriter: frame " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + " does not match the video size " +
                      std::to_string(width_) + "x" + std::to_string(height_);
    }
    return false;
  }
  SigpipeGuard guard;
  const bool ok = std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) == frame.rgb.size();
  if (!ok) {
    if (result_.error.empty()) {
      result_.error =
          std::string("VideoWriter: ffmpeg stopped reading frames: ") + std::strerror(errno);
    }
    return false;
  }
  ++result_.frames;
  return true;
}

VideoResult VideoWriter::close() {
  if (closed_) return result_;
  closed_ = true;
  if (pipe_ == nullptr) return result_;
  int status = -1;
  {
    SigpipeGuard guard;
    status = ::pclose(pipe_);
  }
  pipe_ = nullptr;
  if (status != -1 && WIFEXITED(status)) {
    result_.exitStatus = WEXITSTATUS(status);
  }
  if (result_.exitStatus != 0 && result_.error.empty()) {
    result_.error = "VideoWriter: ffmpeg failed (exit status " +
                    std::to_string(result_.exitStatus) + "): " + command_;
  }
  result_.ok = result_.exitStatus == 0 && result_.error.empty();
  return result_;
}

}  // namespace uav::render
