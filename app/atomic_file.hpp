// Output files appear whole or not at all: written to a temporary beside the target, then renamed.
#pragma once

#include <cstddef>

#include <string>

namespace rfem::app {

/// Writes `contents` to `path` atomically. Throws std::runtime_error naming the path on failure;
/// an existing file at `path` is then left untouched.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// The same, streamed: write() pieces through a small buffer, then commit() renames the
/// temporary over `path`. Destroyed without commit() (an exception, a failed run), it removes
/// the temporary and leaves `path` untouched. Every failure throws std::runtime_error naming
/// the path. Streaming spares the memory of the whole text (and its page faults).
class AtomicFileWriter {
public:
    explicit AtomicFileWriter(const std::string& path);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(const char* data, std::size_t size);
    void write(const std::string& text) { write(text.data(), text.size()); }
    void commit();

private:
    void flush();
    [[noreturn]] void fail(const std::string& why);

    std::string path_, temporary_;
    int fd_ = -1;
    std::size_t used_ = 0;
    char buffer_[1 << 15];
};

}  // namespace rfem::app
