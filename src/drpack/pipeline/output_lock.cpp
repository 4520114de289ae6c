#include "drpack/pipeline/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "drpack/core/error.hpp"

namespace drpack {

OutputLock::OutputLock(const std::string& dir) {
  const std::string path = dir + "/.drpack.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(fmt::format("{}: cannot create the lock file: {}", path, std::strerror(errno)));
  // flock is released by the kernel when the process ends, kill -9 included: no stale locks.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof(pid) - 1, 0);
    ::close(fd_);
    throw InputError("-o",
                     fmt::format("another drpack run (pid {}) is writing into {}; wait for it to end or "
                                 "choose another folder",
                                 n > 0 ? std::string(pid, n) : "?", dir));
  }
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0)
    spdlog::warn("{}: could not record this run's pid", path);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace drpack
