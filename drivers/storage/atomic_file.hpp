// A file that appears under its final name only when complete: written as
// ".<name>.partial" beside it, flushed to disk and renamed on commit(). An
// uncommitted file is removed when the object dies, so a failed run never
// leaves output that looks complete.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"

namespace stridecam {

class AtomicFile {
 public:
  AtomicFile() = default;
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  Status open(const std::string& dir, std::string_view name);
  Status write(std::string_view text);
  Status commit();  // flush, fsync, rename into place
  void discard();

  bool is_open() const { return file_ != nullptr; }
  const std::string& final_path() const { return final_path_; }

 private:
  std::FILE* file_ = nullptr;
  std::string partial_path_;
  std::string final_path_;
};

// Creates DIR (and parents) and proves it writable; the message names the problem.
Status prepare_output_directory(const std::string& dir);

}  // namespace stridecam
