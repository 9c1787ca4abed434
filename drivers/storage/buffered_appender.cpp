#include "drivers/storage/buffered_appender.hpp"

#include <cstring>

#include "algo/core/check.hpp"

namespace stridecam {

BufferedAppender::BufferedAppender(std::unique_ptr<AppendFile> file, std::size_t buffer_bytes)
    : file_(std::move(file)), buffer_(buffer_bytes) {
  STRIDECAM_CHECK(file_ != nullptr && buffer_bytes > 0);
}

Status BufferedAppender::open(const std::string& path) {
  used_ = 0;
  buffered_records_ = records_written_ = records_refused_ = file_bytes_ = 0;
  disk_full_ = false;
  failure_ = Status::ok();
  return file_->open(path);
}

Status BufferedAppender::append(std::string_view record) {
  if (!failure_.is_ok()) {
    ++records_refused_;
    return failure_;
  }
  if (record.size() > buffer_.size()) {
    ++records_refused_;
    return Status::error(StatusCode::kInvalidArgument, "record of %zu bytes exceeds the buffer",
                         record.size());
  }
  if (used_ + record.size() > buffer_.size()) {
    if (Status s = flush(); !s) {
      ++records_refused_;
      return s;
    }
  }
  std::memcpy(buffer_.data() + used_, record.data(), record.size());
  used_ += record.size();
  ++buffered_records_;
  return Status::ok();
}

Status BufferedAppender::flush() {
  if (!failure_.is_ok()) return failure_;
  if (!file_->is_open()) return Status::error(StatusCode::kFailedPrecondition, "file not open");
  if (used_ > 0) {
    Status s = file_->append({buffer_.data(), used_});
    if (s) s = file_->sync();
    if (!s) {
      // Cut off what part of the buffer made it, so the file ends on a record.
      (void)file_->truncate(file_bytes_);
      disk_full_ = s.code() == StatusCode::kResourceExhausted;
      records_refused_ += buffered_records_;
      buffered_records_ = 0;
      used_ = 0;
      failure_ = s;
      return s;
    }
    file_bytes_ += used_;
    records_written_ += buffered_records_;
    buffered_records_ = 0;
    used_ = 0;
  }
  return Status::ok();
}

Status BufferedAppender::close() {
  Status s = file_->is_open() ? flush() : Status::ok();
  file_->close();
  return s;
}

}  // namespace stridecam
