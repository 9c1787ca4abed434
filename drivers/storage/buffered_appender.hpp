// A record file written in whole records through a buffer sized once: records
// collect in memory and reach the file on flush() (write + fdatasync), so a
// crash loses at most what came since the last flush and never leaves half a
// record behind a good one (a torn tail is cut off on failure and at
// recovery). When the disk is full the appender stops for good and refuses
// (and counts) every later record; the caller keeps running.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/storage/append_file.hpp"

namespace stridecam {

class BufferedAppender {
 public:
  BufferedAppender(std::unique_ptr<AppendFile> file, std::size_t buffer_bytes);

  Status open(const std::string& path);
  // Queues one whole record; flushes first when the buffer cannot take it.
  // kResourceExhausted once the disk is full (the record is not written).
  Status append(std::string_view record);
  Status flush();
  Status close();  // flush, sync, close

  bool disk_full() const { return disk_full_; }
  std::uint64_t records_written() const { return records_written_; }  // reached the file
  std::uint64_t records_refused() const { return records_refused_; }
  std::uint64_t file_bytes() const { return file_bytes_; }

 private:
  std::unique_ptr<AppendFile> file_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::uint64_t buffered_records_ = 0;
  std::uint64_t records_written_ = 0;
  std::uint64_t records_refused_ = 0;
  std::uint64_t file_bytes_ = 0;
  bool disk_full_ = false;
  Status failure_;
};

}  // namespace stridecam
