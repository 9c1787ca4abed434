#include "tests/bench/domain_sets.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "tests/synth/domain.hpp"

namespace stridecam::bench {
namespace {

// A benchmark unpacks, reads and deletes clips inside the shared cache, so two
// benchmarks on one set at once would pull files from under each other: the
// second waits. The lock is held until the process ends.
Status lock_set_cache(const std::filesystem::path& root) {
  static std::set<std::string> held;  // a second flock() in this process would wait on itself
  if (!held.insert(root.string()).second) return Status::ok();
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  const std::string path = (root / ".lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return Status::error(StatusCode::kIoError, "cannot open '%s'", path.c_str());
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    std::fprintf(stderr, "set %s: another benchmark is using it; waiting\n",
                 root.filename().c_str());
    if (::flock(fd, LOCK_EX) != 0) {
      ::close(fd);
      return Status::error(StatusCode::kIoError, "cannot lock '%s'", path.c_str());
    }
  }
  return Status::ok();  // fd stays open: released when the process exits
}

}  // namespace

SetClip clip_of_directory(const std::filesystem::path& dir) {
  const std::filesystem::path normal = dir.lexically_normal();
  const std::string name = normal.filename().empty() ? normal.parent_path().filename().string()
                                                     : normal.filename().string();
  return SetClip{name, dir, "-", "-", "-", "-"};
}

Result<std::vector<SetClip>> prepare_set(std::string_view set) {
  auto clips = synth::domain_set(set);
  if (!clips) return clips.status();
  const std::filesystem::path root =
      std::filesystem::path(STRIDECAM_BENCH_CACHE_DIR) / "sets" / std::string(set);
  STRIDECAM_RETURN_IF_ERROR(lock_set_cache(root));
  std::vector<SetClip> out;
  double rendered_s = 0;
  int rendered = 0;
  for (const synth::DomainClip& c : clips.value()) {
    const auto start = std::chrono::steady_clock::now();
    bool fresh = false;
    STRIDECAM_RETURN_IF_ERROR(synth::ensure_domain_clip(c, root / c.name, &fresh));
    if (fresh) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "set %.*s: rendered %s in %.1f s\n", static_cast<int>(set.size()),
                   set.data(), c.name.c_str(), s);
      rendered_s += s;
      ++rendered;
    }
    const synth::DomainLook& l = c.options.look;
    out.push_back({c.name, root / c.name, synth::trial_name(c.trial),
                   synth::encoding_name(l.encoding), l.scene_kind, l.body_kind});
  }
  if (rendered > 0)
    std::fprintf(stderr, "set %.*s: %d clips rendered in %.1f s\n", static_cast<int>(set.size()),
                 set.data(), rendered, rendered_s);
  return out;
}

UnpackedClip::UnpackedClip(const SetClip& clip) : dir_(clip.dir) {
  status_ = synth::unpack_domain_clip(dir_);
}

UnpackedClip::~UnpackedClip() {
  synth::remove_unpacked(dir_);
}

void print_axis_breakdown(const std::vector<SetClip>& clips, const std::vector<double>& figure,
                          const char* name, bool higher_is_better) {
  // NaN (a clip the pipeline gave up on) is worse than any number.
  const auto worse = [&](double a, double b) {
    if (std::isnan(b)) return false;
    return std::isnan(a) || (higher_is_better ? a < b : a > b);
  };
  const auto axis = [&](const char* title, std::string SetClip::*key) {
    std::map<std::string, std::pair<double, std::string>> worst;  // value, clip
    for (std::size_t i = 0; i < clips.size() && i < figure.size(); ++i) {
      const std::string& k = clips[i].*key;
      auto it = worst.find(k);
      if (it == worst.end() || worse(figure[i], it->second.first))
        worst[k] = {figure[i], clips[i].name};
    }
    std::printf("  worst %s by %-8s", name, title);
    for (const auto& [k, v] : worst)
      std::printf("  %s %.4g (%s)", k.c_str(), v.first, v.second.c_str());
    std::printf("\n");
  };
  axis("encoding", &SetClip::encoding);
  axis("scene", &SetClip::scene_kind);
  axis("body", &SetClip::body_kind);
}

}  // namespace stridecam::bench
