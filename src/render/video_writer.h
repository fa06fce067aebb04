#pragma once

#include <cstdio>
#include <string>

#include "render/image.h"

namespace uav::render {

/// Options of a VideoWriter.
struct VideoOptions {
  int fps = 30;                   ///< frames per second
  std::string ffmpeg = "ffmpeg";  ///< program name (looked up in PATH) or path
  int crf = 18;                   ///< libx264 quality for .mp4, 0 (lossless) .. 51
  /// .mp4 needs even dimensions (yuv420p): true pads odd sizes by one white row/column,
  /// false rejects them.
  bool padToEven = true;
};

/// Outcome of VideoWriter::close().
struct VideoResult {
  bool ok = false;         ///< ffmpeg exited with status 0 and every frame was written
  int exitStatus = -1;     ///< ffmpeg's exit status (-1 when it did not run or was killed)
  std::size_t frames = 0;  ///< frames handed to ffmpeg
  std::string error;       ///< why, when not ok
};

/// Streams frames to an ffmpeg child (popen, rawvideo rgb24 on its stdin) that writes an .mp4
/// (libx264, yuv420p) or a .gif (palettegen + paletteuse in one pass). ffmpeg runs quietly
/// (-loglevel error) and overwrites the output (-y).
class VideoWriter {
 public:
  /// Starts ffmpeg for `path` (.mp4 or .gif, by extension) with frames of width x height px.
  /// Throws std::runtime_error with a clear message when ffmpeg is not found, the extension is
  /// unsupported, the size is invalid (or odd for .mp4 with padToEven false), or the pipe
  /// cannot be opened.
  VideoWriter(const std::string& path, int width, int height, VideoOptions options = {});
  /// Closes (as close()) if still open; the result is lost.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame; it must be width x height. Returns false (and close() will report why)
  /// when the size is wrong or ffmpeg has stopped reading.
  bool addFrame(const Image& frame);
  /// Ends the stream, waits for ffmpeg, and reports. Idempotent.
  VideoResult close();

  /// The ffmpeg command line, for logs.
  const std::string& command() const { return command_; }

 private:
  std::FILE* pipe_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::string command_;
  VideoResult result_;
  bool closed_ = false;
};

/// Full path of `program` if it is an executable file or found in PATH; empty otherwise.
std::string findExecutable(const std::string& program);

}  // namespace uav::render
