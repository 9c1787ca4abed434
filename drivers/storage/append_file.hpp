// The one write path of session recording, behind an interface so tests can
// make the disk fill up at a chosen byte (LimitedAppendFile) without mounting
// anything. append() reports ENOSPC/EFBIG/EDQUOT as kResourceExhausted.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "algo/core/status.hpp"

namespace stridecam {

class AppendFile {
 public:
  virtual ~AppendFile() = default;
  // Creates the file, or opens an existing one to append to it.
  virtual Status open(const std::string& path) = 0;
  // All bytes or an error; after an error some of them may be on disk.
  virtual Status append(std::span<const char> bytes) = 0;
  virtual Status truncate(std::uint64_t size_bytes) = 0;
  virtual Status sync() = 0;  // the data is on the medium when this returns ok
  virtual void close() = 0;
  virtual bool is_open() const = 0;
};

class PosixAppendFile final : public AppendFile {
 public:
  PosixAppendFile() = default;
  ~PosixAppendFile() override { close(); }
  PosixAppendFile(const PosixAppendFile&) = delete;
  PosixAppendFile& operator=(const PosixAppendFile&) = delete;

  Status open(const std::string& path) override;
  Status append(std::span<const char> bytes) override;
  Status truncate(std::uint64_t size_bytes) override;
  Status sync() override;
  void close() override;
  bool is_open() const override { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// A disk with `free_bytes` left, shared by every file made from it: the write
// that crosses the limit puts what fits on disk, then fails with ENOSPC.
class LimitedDisk {
 public:
  explicit LimitedDisk(std::uint64_t free_bytes) : free_bytes_(free_bytes) {}
  std::uint64_t take(std::uint64_t wanted);  // how many of `wanted` fit
  std::uint64_t free_bytes() const { return free_bytes_; }

 private:
  std::uint64_t free_bytes_;
};

class LimitedAppendFile final : public AppendFile {
 public:
  explicit LimitedAppendFile(LimitedDisk& disk) : disk_(disk) {}
  Status open(const std::string& path) override { return file_.open(path); }
  Status append(std::span<const char> bytes) override;
  Status truncate(std::uint64_t size_bytes) override { return file_.truncate(size_bytes); }
  Status sync() override { return file_.sync(); }
  void close() override { file_.close(); }
  bool is_open() const override { return file_.is_open(); }

 private:
  LimitedDisk& disk_;
  PosixAppendFile file_;
};

}  // namespace stridecam
