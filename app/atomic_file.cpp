#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rfem::app {

AtomicFileWriter::AtomicFileWriter(const std::string& path)
    : path_(path), temporary_(path + ".tmp-" + std::to_string(::getpid())) {
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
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

void AtomicFileWriter::flush() {
    for (std::size_t done = 0; done < used_;) {
        const ssize_t n = ::write(fd_, buffer_ + done, used_ - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(n < 0 ? std::strerror(errno) : "write failed");
        done += static_cast<std::size_t>(n);
    }
    used_ = 0;
}

void AtomicFileWriter::write(const char* data, std::size_t size) {
    if (fd_ < 0) throw std::runtime_error("cannot write " + path_ + ": already committed");
    while (size > 0) {
        if (used_ == sizeof buffer_) flush();
        const std::size_t n = std::min(size, sizeof buffer_ - used_);
        std::memcpy(buffer_ + used_, data, n);
        used_ += n, data += n, size -= n;
    }
}

void AtomicFileWriter::commit() {
    if (fd_ < 0) throw std::runtime_error("cannot write " + path_ + ": already committed");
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

}  // namespace rfem::app
