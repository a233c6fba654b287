// Output files appear whole or not at all: written to a temporary beside the target, then renamed.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace rfem::studies {

/// Writes `contents` to `path` atomically. Throws std::runtime_error naming the path on failure;
/// an existing file at `path` is then left untouched.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// A write to the temporary failed (e.g. the file system is full). The temporary is kept, so
/// that AtomicFileWriter::keepWholeLines() can still put what was written in place.
struct FileWriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The system call that writes: ::write (when empty), or a fault-injecting stand-in in tests.
using WriteCall = std::function<ssize_t(int fd, const void* data, std::size_t size)>;

/// The same, streamed: write() pieces through a small buffer, then commit() renames the
/// temporary over `path`. Destroyed without commit() (an exception, a failed run), it removes
/// the temporary and leaves `path` untouched. Every failure throws std::runtime_error naming
/// the path (FileWriteError when a write fails). Streaming spares the memory of the whole text
/// (and its page faults).
class AtomicFileWriter {
public:
    explicit AtomicFileWriter(const std::string& path, WriteCall writeCall = {});
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(const char* data, std::size_t size);
    void write(const std::string& text) { write(text.data(), text.size()); }
    void commit();
    /// After a FileWriteError: cuts the temporary after its last complete line on disk, appends
    /// `lastLine` (if it does not fit, after dropping as many lines as it needs; if it still
    /// does not, without it), and renames it over the path. Returns whether `lastLine` fit.
    /// Throws std::runtime_error if the file cannot be put in place.
    bool keepWholeLines(const std::string& lastLine);

private:
    void flush();
    bool writeFully(const char* data, std::size_t size, std::string& error);
    [[noreturn]] void fail(const std::string& why);

    std::string path_, temporary_;
    WriteCall writeCall_;
    int fd_ = -1;
    bool writeFailed_ = false;
    std::uint64_t onDisk_ = 0;            // bytes written to the temporary
    std::uint64_t wholeLinesOnDisk_ = 0;  // of them, up to and with the last '\n'
    std::size_t used_ = 0;
    char buffer_[1 << 15];
};

}  // namespace rfem::studies
