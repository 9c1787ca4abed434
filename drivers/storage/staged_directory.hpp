// A directory of results that is replaced whole or not at all. The new set is
// written into a hidden folder beside the target (".NAME.staging-PID") and
// swapped in with one renameat2(RENAME_EXCHANGE) (a plain rename when the
// target does not exist yet), so a reader of the target sees the old complete
// set or the new complete set, never a mix. An uncommitted folder is removed
// when the object dies, with any parent folders it had to create; one left by
// a killed run is removed by the next run into the same target.
//
// The target belongs to its writer: an existing one may hold only the names
// the writer owns, so replacing it never deletes anything of the user's.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "algo/core/status.hpp"

namespace stridecam {

class StagedDirectory {
 public:
  StagedDirectory() = default;
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Checks that `target` can be replaced (it is a directory holding only
  // `own_names`, or does not exist) and creates the staging folder.
  Status open(const std::string& target, std::span<const std::string_view> own_names);
  // Where the new set is written.
  const std::string& staging_path() const { return staging_; }
  // Makes the staged set the target's content, atomically; removes the old one.
  Status commit();
  void discard();

 private:
  std::string target_;
  std::string staging_;
  std::string created_parent_;  // the topmost parent open() created, or ""
};

}  // namespace stridecam
