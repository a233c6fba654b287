// A video written by piping raw RGBA frames to Debian's `ffmpeg` executable (.mp4: H.264,
// .gif: a palette made from the whole clip). ffmpeg is started with an argument vector
// (posix_spawnp), never through a shell, so no file name can inject a command. The video is
// encoded into a temporary beside the target and renamed over it only when ffmpeg succeeded:
// a failure (a bad path, a full disk, ffmpeg killed or missing) leaves no half-written video.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_image.hpp"

namespace rfem::app {

/// Why a video could not be written; the message names the file and the cause.
struct VideoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// "mp4" or "gif" from the output's extension, or "" when it is neither.
std::string videoFormatOf(const std::string& path);

/// The argument vector of ffmpeg for `format` ("mp4" or "gif") reading width×height RGBA frames
/// at `fps` from its standard input and writing `output`. Exposed for tests.
std::vector<std::string> ffmpegArguments(const std::string& format, int width, int height, double fps,
                                         const std::string& output);

class VideoEncoder {
public:
    /// Starts ffmpeg (found on PATH, or the executable RFEM_FFMPEG names) to encode into a
    /// temporary beside `path`. Throws VideoError if ffmpeg is missing, the format unknown, the
    /// size not even (H.264 needs even sides) or the directory not writable.
    VideoEncoder(const std::string& path, int width, int height, double fps);
    /// Without finish(): stops ffmpeg and removes the temporary.
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// Sends one frame (width×height). Throws VideoError if ffmpeg has gone (killed, disk full).
    void addFrame(const render::RgbaImage& frame);
    /// Waits for ffmpeg; on success renames the temporary to the path. Throws VideoError with
    /// ffmpeg's last message otherwise (the temporary removed).
    void finish();

    int frames() const { return frames_; }

private:
    void abandon();
    std::string readErrors();

    std::string path_, temporary_;
    int width_, height_;
    pid_t pid_ = -1;
    int input_ = -1, errors_ = -1;  // ffmpeg's standard input (ours to write) and standard error
    int frames_ = 0;
};

}  // namespace rfem::app
