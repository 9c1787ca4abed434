#include "drivers/storage/session_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "drivers/storage/atomic_file.hpp"

namespace stridecam {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kPrefix = "session-";

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// The sequence number of "session-000042[.partial]", or -1.
int sequence_of(std::string_view name) {
  if (name.substr(0, kPrefix.size()) != kPrefix) return -1;
  int value = 0, digits = 0;
  for (std::size_t i = kPrefix.size(); i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) {
    value = value * 10 + (name[i] - '0');
    ++digits;
  }
  return digits > 0 ? value : -1;
}

Status io_error(const char* what, const std::string& path, const std::error_code& ec) {
  const bool full = ec == std::errc::no_space_on_device;
  return Status::error(full ? StatusCode::kResourceExhausted : StatusCode::kIoError,
                       "cannot %s '%s': %s", what, path.c_str(), ec.message().c_str());
}

}  // namespace

Status sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    return Status::error(StatusCode::kIoError, "cannot open '%s': %s", dir.c_str(),
                         std::strerror(errno));
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) {
    return Status::error(StatusCode::kIoError, "cannot sync '%s': %s", dir.c_str(),
                         std::strerror(err));
  }
  return Status::ok();
}

namespace {

// Cuts the file after its last '\n'. With `header_line`, a file with no '\n'
// at all is a header torn before its newline: the newline is added instead.
Result<std::uint64_t> trim_torn(const std::string& path, bool header_line) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    return Status::error(StatusCode::kIoError, "cannot open '%s': %s", path.c_str(),
                         std::strerror(errno));
  }
  const off_t size = ::lseek(fd, 0, SEEK_END);
  off_t keep = 0;
  char chunk[4096];
  for (off_t end = size; end > 0 && keep == 0;) {
    const off_t begin = end > static_cast<off_t>(sizeof chunk) ? end - sizeof chunk : 0;
    const ssize_t n = ::pread(fd, chunk, static_cast<std::size_t>(end - begin), begin);
    if (n <= 0) break;
    for (ssize_t i = n - 1; i >= 0; --i) {
      if (chunk[i] == '\n') {
        keep = begin + i + 1;
        break;
      }
    }
    end = begin;
  }
  Status status;
  if (header_line && keep == 0 && size > 0) {
    if (::pwrite(fd, "\n", 1, size) != 1 || ::fsync(fd) != 0) {
      status = Status::error(StatusCode::kIoError, "cannot complete the header of '%s': %s",
                             path.c_str(), std::strerror(errno));
    }
    keep = size;
  } else if (keep < size && (::ftruncate(fd, keep) != 0 || ::fsync(fd) != 0)) {
    status = Status::error(StatusCode::kIoError, "cannot trim '%s': %s", path.c_str(),
                           std::strerror(errno));
  }
  ::close(fd);
  if (!status) return status;
  return static_cast<std::uint64_t>(size - keep);
}

}  // namespace

Result<std::uint64_t> trim_torn_tail(const std::string& path) {
  return trim_torn(path, false);
}

Result<std::uint64_t> trim_torn_csv(const std::string& path) {
  return trim_torn(path, true);
}

std::uint64_t count_csv_rows(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t lines = 0;
  for (std::string line; std::getline(in, line);)
    ++lines;
  return lines > 0 ? lines - 1 : 0;
}

Status SessionStore::prepare() const {
  return prepare_output_directory(root_);
}

int SessionStore::next_sequence() const {
  int highest = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root_, ec))
    highest = std::max(highest, sequence_of(entry.path().filename().string()));
  return highest + 1;
}

Result<std::vector<RecoveredSession>> SessionStore::recover_interrupted(
    const std::function<std::string(const std::string& dir)>& summary_of) const {
  std::vector<std::string> partials;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root_, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && sequence_of(name) >= 0 && ends_with(name, kPartialSuffix))
      partials.push_back(entry.path().string());
  }
  if (ec) return io_error("read", root_, ec);
  std::sort(partials.begin(), partials.end());
  std::vector<RecoveredSession> out;
  for (const std::string& dir : partials) {
    RecoveredSession r;
    for (const auto& file : fs::directory_iterator(dir, ec)) {
      if (file.path().extension() != ".csv") continue;
      auto cut = trim_torn_csv(file.path().string());
      if (!cut) return cut.status();
      r.bytes_cut += cut.value();
      r.csv_rows += count_csv_rows(file.path().string());
    }
    auto committed = commit_session(dir, summary_of(dir));
    if (!committed) return committed.status();
    r.dir = committed.value();
    out.push_back(std::move(r));
  }
  return out;
}

Result<std::string> SessionStore::begin_session(std::string_view config_text) const {
  char name[64];
  std::snprintf(name, sizeof name, "session-%06d%.*s", next_sequence(),
                static_cast<int>(kPartialSuffix.size()), kPartialSuffix.data());
  const std::string dir = root_ + "/" + name;
  std::error_code ec;
  if (!fs::create_directory(dir, ec)) return io_error("create", dir, ec);
  STRIDECAM_RETURN_IF_ERROR(write_file(dir, "config.txt", config_text));
  STRIDECAM_RETURN_IF_ERROR(sync_directory(root_));
  return dir;
}

Status SessionStore::write_file(const std::string& partial_dir, std::string_view name,
                                std::string_view text) const {
  AtomicFile file;
  STRIDECAM_RETURN_IF_ERROR(file.open(partial_dir, name));
  STRIDECAM_RETURN_IF_ERROR(file.write(text));
  STRIDECAM_RETURN_IF_ERROR(file.commit());
  return sync_directory(partial_dir);
}

Result<std::string> SessionStore::commit_session(const std::string& partial_dir,
                                                 std::string_view summary_json) const {
  if (!ends_with(partial_dir, kPartialSuffix)) {
    return Status::error(StatusCode::kInvalidArgument, "'%s' is not an open session",
                         partial_dir.c_str());
  }
  STRIDECAM_RETURN_IF_ERROR(write_file(partial_dir, kSummaryName, summary_json));
  const std::string final_dir = partial_dir.substr(0, partial_dir.size() - kPartialSuffix.size());
  std::error_code ec;
  fs::rename(partial_dir, final_dir, ec);
  if (ec) return io_error("rename", partial_dir, ec);
  STRIDECAM_RETURN_IF_ERROR(sync_directory(fs::path(final_dir).parent_path().string()));
  return final_dir;
}

std::vector<std::string> SessionStore::committed_sessions() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root_, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && sequence_of(name) >= 0 && !ends_with(name, kPartialSuffix))
      out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace stridecam
