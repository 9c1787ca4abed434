#include "drivers/storage/staged_directory.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace stridecam {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kStagingInfix = ".staging-";
constexpr const char* kOldSuffix = ".old";  // the old set, where the exchange is unsupported

std::string staging_prefix(const fs::path& target) {
  return "." + target.filename().string() + std::string(kStagingInfix);
}

// Staging folders beside `target` whose writer is gone (killed mid-run or
// between the swap and the removal of the old set).
void remove_abandoned_staging(const fs::path& target) {
  const std::string prefix = staging_prefix(target);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (end == nullptr || (*end != '\0' && std::strcmp(end, kOldSuffix) != 0) || pid <= 0) continue;
    if (pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(e.path(), ignored);
    }
  }
}

// A name the writer owns, or litter of an older writer's per-file renames.
bool owned(std::string_view name, std::span<const std::string_view> own_names) {
  if (std::find(own_names.begin(), own_names.end(), name) != own_names.end()) return true;
  constexpr std::string_view kPartial = ".partial";
  return name.size() > kPartial.size() + 1 && name.front() == '.' &&
         name.substr(name.size() - kPartial.size()) == kPartial;
}

// `shown` is the target as the user gave it, for messages.
Status check_replaceable(const fs::path& target, const std::string& shown,
                         std::span<const std::string_view> own_names) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return Status::ok();
  if (!fs::is_directory(st)) {
    return Status::error(StatusCode::kIoError,
                         "cannot create output directory '%s': a file of that name exists",
                         shown.c_str());
  }
  for (const fs::directory_entry& e : fs::directory_iterator(target, ec)) {
    const std::string name = e.path().filename().string();
    if (!owned(name, own_names)) {
      return Status::error(StatusCode::kInvalidArgument,
                           "output directory '%s' holds '%s', which is not one of the results: "
                           "give a new or empty directory (its whole content is replaced)",
                           shown.c_str(), name.c_str());
    }
  }
  if (ec) {
    return Status::error(StatusCode::kIoError, "cannot read output directory '%s': %s",
                         shown.c_str(), ec.message().c_str());
  }
  return Status::ok();
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// renameat2(RENAME_EXCHANGE): both names stay valid throughout. Where the
// kernel or file system lacks it, two renames: the target is briefly absent,
// but never mixed. Afterwards `old_set` names what to remove.
bool swap_in(const std::string& staging, const std::string& target, std::string& old_set) {
#if defined(SYS_renameat2)
  constexpr unsigned kRenameExchange = 1U << 1;
  if (::syscall(SYS_renameat2, AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(),
                kRenameExchange) == 0) {
    old_set = staging;
    return true;
  }
  if (errno != ENOSYS && errno != EINVAL) return false;
#endif
  old_set = staging + kOldSuffix;
  if (::rename(target.c_str(), old_set.c_str()) != 0) return false;
  if (::rename(staging.c_str(), target.c_str()) == 0) return true;
  const int err = errno;
  ::rename(old_set.c_str(), target.c_str());
  errno = err;
  return false;
}

}  // namespace

StagedDirectory::~StagedDirectory() {
  discard();
}

Status StagedDirectory::open(const std::string& target,
                             std::span<const std::string_view> own_names) {
  discard();
  std::error_code ec;
  // Absolute and without a trailing "/" or "." so the staging folder sits beside it.
  const fs::path path = fs::weakly_canonical(fs::absolute(target, ec), ec);
  if (ec || path.filename().empty() || path == path.root_path()) {
    return Status::error(StatusCode::kIoError, "cannot use output directory '%s'", target.c_str());
  }
  STRIDECAM_RETURN_IF_ERROR(check_replaceable(path, target, own_names));
  fs::path missing;
  for (fs::path p = path.parent_path(); !fs::exists(p, ec) && p != p.root_path();
       p = p.parent_path())
    missing = p;
  fs::create_directories(path.parent_path(), ec);
  if (ec || !fs::is_directory(path.parent_path(), ec)) {
    return Status::error(StatusCode::kIoError, "cannot create output directory '%s': %s",
                         target.c_str(), ec ? ec.message().c_str() : "a file of that name exists");
  }
  created_parent_ = missing.string();
  target_ = path.string();
  remove_abandoned_staging(path);
  staging_ = (path.parent_path() / (staging_prefix(path) + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    const std::string why = ec.message();
    discard();
    return Status::error(StatusCode::kIoError, "output directory '%s' is not writable: %s",
                         target.c_str(), why.c_str());
  }
  return Status::ok();
}

Status StagedDirectory::commit() {
  if (staging_.empty())
    return Status::error(StatusCode::kFailedPrecondition, "no staged directory");
  sync_directory(staging_);
  std::error_code ec;
  const bool replace = fs::exists(fs::symlink_status(target_, ec));
  std::string old_set;
  if (replace ? !swap_in(staging_, target_, old_set)
              : ::rename(staging_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    discard();
    return Status::error(StatusCode::kIoError, "cannot put the results in '%s': %s",
                         target_.c_str(), std::strerror(err));
  }
  sync_directory(fs::path(target_).parent_path());
  if (!old_set.empty()) fs::remove_all(old_set, ec);
  staging_.clear();
  created_parent_.clear();
  return Status::ok();
}

void StagedDirectory::discard() {
  if (staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!created_parent_.empty()) fs::remove_all(created_parent_, ec);
  staging_.clear();
  created_parent_.clear();
}

}  // namespace stridecam
