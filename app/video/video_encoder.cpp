#include "video/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace rfem::app {
namespace {

std::string directoryOf(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string fileNameOf(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The ffmpeg to start: $RFEM_FFMPEG, else "ffmpeg" on PATH; "" when none is executable.
std::string findFfmpeg() {
    if (const char* chosen = std::getenv("RFEM_FFMPEG"); chosen && *chosen)
        return ::access(chosen, X_OK) == 0 ? chosen : "";
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::string candidate = (end > start ? dirs.substr(start, end - start) : ".") + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return "";
}

}  // namespace

std::string videoFormatOf(const std::string& path) {
    const auto endsWith = [&](const char* suffix) {
        const size_t n = std::strlen(suffix);
        return path.size() > n && path.compare(path.size() - n, n, suffix) == 0;
    };
    if (endsWith(".mp4")) return "mp4";
    if (endsWith(".gif")) return "gif";
    return "";
}

std::vector<std::string> ffmpegArguments(const std::string& format, int width, int height, double fps,
                                         const std::string& output) {
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%dx%d", width, height);
    std::snprintf(rate, sizeof rate, "%.9g", fps);
    std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
                                     "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "pipe:0"};
    if (format == "gif") {
        // one palette for the whole clip: the link's colours stay steady from frame to frame
        args.insert(args.end(), {"-filter_complex", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse",
                                 "-f", "gif"});
    } else {
        args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast", "-crf", "20",
                                 "-movflags", "+faststart", "-f", "mp4"});
    }
    // a name that begins with '-' would be read as an option
    args.push_back(output.empty() || output[0] == '/' ? output : "./" + output);
    return args;
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
    const std::string format = videoFormatOf(path);
    if (format.empty()) throw VideoError("the video must be a .mp4 or .gif file, not '" + path + "'");
    if (format == "mp4" && (width % 2 != 0 || height % 2 != 0))
        throw VideoError("an .mp4 video needs an even width and height (H.264 with 4:2:0 colour), not " +
                         std::to_string(width) + "x" + std::to_string(height));
    if (!(fps > 0.0) || !std::isfinite(fps)) throw VideoError("the frame rate must be > 0");
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
        throw VideoError("cannot write " + path + ": the ffmpeg executable was not found on PATH (install the Debian package 'ffmpeg')");
    const std::string directory = directoryOf(path);
    struct stat st {};
    if (::stat(directory.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw VideoError("cannot write " + path + ": no directory " + directory);
    if (::access(directory.c_str(), W_OK) != 0)
        throw VideoError("cannot write " + path + ": " + std::strerror(errno));
    temporary_ = directory + "/." + fileNameOf(path) + ".part-" + std::to_string(::getpid()) + "." + format;

    int in[2], err[2];
    if (::pipe2(in, O_CLOEXEC) != 0) throw VideoError(std::string("cannot start ffmpeg: ") + std::strerror(errno));
    if (::pipe2(err, O_CLOEXEC) != 0) {
        ::close(in[0]), ::close(in[1]);
        throw VideoError(std::string("cannot start ffmpeg: ") + std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    const std::vector<std::string> args = ffmpegArguments(format, width, height, fps, temporary_);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int spawned = ::posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]), ::close(err[1]);
    input_ = in[1], errors_ = err[0];
    if (spawned != 0) {
        pid_ = -1;
        abandon();
        throw VideoError("cannot start " + ffmpeg + ": " + std::strerror(spawned));
    }
    // ffmpeg's stderr is read at the end; keep it from blocking ffmpeg if it talks a lot
    ::fcntl(errors_, F_SETFL, ::fcntl(errors_, F_GETFL) | O_NONBLOCK);
}

VideoEncoder::~VideoEncoder() { abandon(); }

std::string VideoEncoder::readErrors() {
    std::string text;
    if (errors_ < 0) return text;
    char buffer[4096];
    for (;;) {
        const ssize_t got = ::read(errors_, buffer, sizeof buffer);
        if (got <= 0) break;
        text.append(buffer, static_cast<size_t>(got));
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const size_t lastLine = text.find_last_of('\n');
    return lastLine == std::string::npos ? text : text.substr(lastLine + 1);
}

void VideoEncoder::abandon() {
    if (input_ >= 0) ::close(input_), input_ = -1;
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
    }
    if (errors_ >= 0) ::close(errors_), errors_ = -1;
    if (!temporary_.empty()) ::unlink(temporary_.c_str()), temporary_.clear();
}

void VideoEncoder::addFrame(const render::RgbaImage& frame) {
    if (frame.width != width_ || frame.height != height_)
        throw VideoError("a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                         " for a video of " + std::to_string(width_) + "x" + std::to_string(height_));
    if (input_ < 0) throw VideoError("cannot write " + path_ + ": the encoder is closed");
    // a gone ffmpeg must fail the write (EPIPE), not kill this process
    struct sigaction ignore {}, previous {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &previous);
    const std::uint8_t* data = frame.pixels.data();
    size_t left = frame.pixels.size();
    int error = 0;
    while (left > 0) {
        const ssize_t wrote = ::write(input_, data, left);
        if (wrote < 0) {
            if (errno == EINTR) continue;
            error = errno;
            break;
        }
        data += wrote, left -= static_cast<size_t>(wrote);
    }
    ::sigaction(SIGPIPE, &previous, nullptr);
    if (error != 0) {
        ::close(input_), input_ = -1;
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        pid_ = -1;
        const std::string said = readErrors();
        std::string why = WIFSIGNALED(status) ? "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status))
                                              : "ffmpeg stopped (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
        abandon();
        throw VideoError("cannot write " + path_ + ": " + why + (said.empty() ? "" : ": " + said));
    }
    ++frames_;
}

void VideoEncoder::finish() {
    if (input_ >= 0) ::close(input_), input_ = -1;
    int status = 0;
    while (pid_ > 0 && ::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    const std::string said = readErrors();
    std::string why;
    if (WIFSIGNALED(status)) why = "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
    else if (WEXITSTATUS(status) != 0) why = "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    else if (frames_ == 0) why = "no frames";
    else if (::rename(temporary_.c_str(), path_.c_str()) != 0) why = std::strerror(errno);
    else temporary_.clear();  // in place: nothing to remove
    if (why.empty()) {
        abandon();
        return;
    }
    abandon();
    throw VideoError("cannot write " + path_ + ": " + why + (said.empty() ? "" : ": " + said));
}

}  // namespace rfem::app
