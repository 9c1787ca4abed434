// The randomised domain's fixed sets (tests/synth/domain.hpp) for the
// benchmarks: `--set dev|holdout` renders the set's clips into the build tree
// on first use (cached by seed), and each benchmark prints its figures per
// clip, then the worst clip of each encoding, scene kind and body kind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam::bench {

struct SetClip {
  std::string name;  // "holdout-03"
  std::filesystem::path dir;
  std::string trial, encoding, scene_kind, body_kind;
};

// Renders what is missing; prints to stderr what it rendered and how long it took.
Result<std::vector<SetClip>> prepare_set(std::string_view set);

// One clip directory as stridecam-synth writes it (a further tuning draw,
// `--clip DIR`): named after the directory, its trial, encoding, scene and
// body unknown ("-").
SetClip clip_of_directory(const std::filesystem::path& dir);

// The clip's video.y4m and masks.y4m while a benchmark reads it (a set is
// cached packed: tests/synth/domain.hpp), then removed again.
class UnpackedClip {
 public:
  explicit UnpackedClip(const SetClip& clip);
  ~UnpackedClip();
  UnpackedClip(const UnpackedClip&) = delete;
  UnpackedClip& operator=(const UnpackedClip&) = delete;
  const Status& status() const { return status_; }

 private:
  std::filesystem::path dir_;
  Status status_ = Status::ok();
};

// The worst value of `figure` among the clips of each encoding, scene kind
// and body kind (lowest when higher is better).
void print_axis_breakdown(const std::vector<SetClip>& clips, const std::vector<double>& figure,
                          const char* figure_name, bool higher_is_better);

}  // namespace stridecam::bench
