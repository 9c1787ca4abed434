#include "drivers/storage/atomic_file.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace stridecam {

AtomicFile::~AtomicFile() {
  discard();
}

Status AtomicFile::open(const std::string& dir, std::string_view name) {
  discard();
  final_path_ = dir + "/" + std::string(name);
  partial_path_ = dir + "/." + std::string(name) + ".partial";
  file_ = std::fopen(partial_path_.c_str(), "wb");
  if (file_ == nullptr) {
    return Status::error(StatusCode::kIoError, "cannot write '%s': %s", final_path_.c_str(),
                         std::strerror(errno));
  }
  return Status::ok();
}

Status AtomicFile::write(std::string_view text) {
  if (file_ == nullptr) return Status::error(StatusCode::kFailedPrecondition, "file is not open");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    return Status::error(errno == ENOSPC ? StatusCode::kResourceExhausted : StatusCode::kIoError,
                         "cannot write '%s': %s", final_path_.c_str(), std::strerror(errno));
  }
  return Status::ok();
}

Status AtomicFile::commit() {
  if (file_ == nullptr) return Status::error(StatusCode::kFailedPrecondition, "file is not open");
  const bool flushed = std::fflush(file_) == 0 && ::fsync(fileno(file_)) == 0;
  const int saved = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (!flushed || std::rename(partial_path_.c_str(), final_path_.c_str()) != 0) {
    const int err = flushed ? errno : saved;
    std::remove(partial_path_.c_str());
    return Status::error(err == ENOSPC ? StatusCode::kResourceExhausted : StatusCode::kIoError,
                         "cannot finish '%s': %s", final_path_.c_str(), std::strerror(err));
  }
  return Status::ok();
}

void AtomicFile::discard() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  file_ = nullptr;
  std::remove(partial_path_.c_str());
}

Status prepare_output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    return Status::error(StatusCode::kIoError, "cannot create output directory '%s': %s",
                         dir.c_str(), ec ? ec.message().c_str() : "a file of that name exists");
  }
  AtomicFile probe;
  if (Status s = probe.open(dir, ".write-test"); !s) {
    return Status::error(StatusCode::kIoError, "output directory '%s' is not writable: %s",
                         dir.c_str(), std::strerror(errno));
  }
  probe.discard();
  return Status::ok();
}

}  // namespace stridecam
