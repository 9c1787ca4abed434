#include "drivers/storage/append_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace stridecam {
namespace {

Status write_error(int err) {
  const bool full = err == ENOSPC || err == EFBIG || err == EDQUOT;
  return Status::error(full ? StatusCode::kResourceExhausted : StatusCode::kIoError,
                       "storage write failed: %s", std::strerror(err));
}

}  // namespace

Status PosixAppendFile::open(const std::string& path) {
  close();
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    return Status::error(StatusCode::kIoError, "cannot open '%s': %s", path.c_str(),
                         std::strerror(errno));
  }
  return Status::ok();
}

Status PosixAppendFile::append(std::span<const char> bytes) {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "file is not open");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return write_error(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  return Status::ok();
}

Status PosixAppendFile::truncate(std::uint64_t size_bytes) {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "file is not open");
  if (::ftruncate(fd_, static_cast<off_t>(size_bytes)) != 0) {
    return Status::error(StatusCode::kIoError, "truncate failed: %s", std::strerror(errno));
  }
  return Status::ok();
}

Status PosixAppendFile::sync() {
  if (fd_ < 0) return Status::error(StatusCode::kFailedPrecondition, "file is not open");
  if (::fdatasync(fd_) != 0) return write_error(errno);
  return Status::ok();
}

void PosixAppendFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::uint64_t LimitedDisk::take(std::uint64_t wanted) {
  const std::uint64_t granted = wanted < free_bytes_ ? wanted : free_bytes_;
  free_bytes_ -= granted;
  return granted;
}

Status LimitedAppendFile::append(std::span<const char> bytes) {
  const std::uint64_t fits = disk_.take(bytes.size());
  if (fits > 0) STRIDECAM_RETURN_IF_ERROR(file_.append(bytes.first(fits)));
  if (fits < bytes.size()) return write_error(ENOSPC);
  return Status::ok();
}

}  // namespace stridecam
