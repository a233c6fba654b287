#include "rfem/studies/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rfem::studies {

AtomicFileWriter::AtomicFileWriter(const std::string& path, WriteCall writeCall)
    : path_(path), temporary_(path + ".tmp-" + std::to_string(::getpid())), writeCall_(std::move(writeCall)) {
    if (!writeCall_) writeCall_ = ::write;
    fd_ = ::open(temporary_.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) {
        ::close(fd_);
        std::remove(temporary_.c_str());
    }
}

void AtomicFileWriter::fail(const std::string& why) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    std::remove(temporary_.c_str());
    throw std::runtime_error("cannot write " + path_ + ": " + why);
}

// Writes all of data to the temporary, keeping count of what reached it; false with `error`
// when a write fails.
bool AtomicFileWriter::writeFully(const char* data, std::size_t size, std::string& error) {
    for (std::size_t done = 0; done < size;) {
        errno = 0;
        const ssize_t n = writeCall_(fd_, data + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? std::strerror(errno) : "write failed";
            return false;
        }
        // the last newline of what was written, found from its end: a row's length away
        const char* chunk = data + done;
        for (std::size_t k = static_cast<std::size_t>(n); k-- > 0;)
            if (chunk[k] == '\n') {
                wholeLinesOnDisk_ = onDisk_ + k + 1;
                break;
            }
        onDisk_ += static_cast<std::uint64_t>(n);
        done += static_cast<std::size_t>(n);
    }
    return true;
}

void AtomicFileWriter::flush() {
    std::string error;
    const bool written = writeFully(buffer_, used_, error);
    used_ = 0;
    if (!written) {
        writeFailed_ = true;
        throw FileWriteError("cannot write " + path_ + ": " + error);
    }
}

bool AtomicFileWriter::keepWholeLines(const std::string& lastLine) {
    if (fd_ < 0 || !writeFailed_) throw std::runtime_error("cannot write " + path_ + ": nothing to keep");
    used_ = 0;
    if (::ftruncate(fd_, static_cast<off_t>(wholeLinesOnDisk_)) != 0) fail(std::strerror(errno));
    onDisk_ = wholeLinesOnDisk_;
    if (::lseek(fd_, 0, SEEK_END) < 0) fail(std::strerror(errno));
    std::string error;
    bool fits = writeFully(lastLine.data(), lastLine.size(), error);
    if (!fits) {
        // make room for the last line by dropping the lines it needs (it says why the file stops)
        const std::uint64_t keep = wholeLinesOnDisk_ > lastLine.size() ? wholeLinesOnDisk_ - lastLine.size() : 0;
        const std::uint64_t from = keep > 4096 ? keep - 4096 : 0;
        std::string tail(static_cast<std::size_t>(keep - from), '\0');
        const ssize_t n = ::pread(fd_, tail.data(), tail.size(), static_cast<off_t>(from));
        const std::size_t newline = n > 0 ? tail.rfind('\n', static_cast<std::size_t>(n) - 1) : std::string::npos;
        wholeLinesOnDisk_ = newline == std::string::npos ? 0 : from + newline + 1;
        if (::ftruncate(fd_, static_cast<off_t>(wholeLinesOnDisk_)) != 0) fail(std::strerror(errno));
        onDisk_ = wholeLinesOnDisk_;
        if (::lseek(fd_, 0, SEEK_END) < 0) fail(std::strerror(errno));
        fits = writeFully(lastLine.data(), lastLine.size(), error);
        if (!fits && ::ftruncate(fd_, static_cast<off_t>(wholeLinesOnDisk_)) != 0) fail(std::strerror(errno));
    }
    writeFailed_ = false;
    commit();
    return fits;
}

void AtomicFileWriter::write(const char* data, std::size_t size) {
    if (fd_ < 0) throw std::runtime_error("cannot write " + path_ + ": already committed");
    if (writeFailed_) throw FileWriteError("cannot write " + path_ + ": an earlier write failed");
    while (size > 0) {
        if (used_ == sizeof buffer_) flush();
        const std::size_t n = std::min(size, sizeof buffer_ - used_);
        std::memcpy(buffer_ + used_, data, n);
        used_ += n, data += n, size -= n;
    }
}

void AtomicFileWriter::commit() {
    if (fd_ < 0) throw std::runtime_error("cannot write " + path_ + ": already committed");
    if (writeFailed_) throw FileWriteError("cannot write " + path_ + ": an earlier write failed");
    flush();
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) fail(std::strerror(errno));
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
    AtomicFileWriter file(path);
    file.write(contents);
    file.commit();
}

}  // namespace rfem::studies
