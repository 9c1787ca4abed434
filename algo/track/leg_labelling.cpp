#include "algo/track/leg_labelling.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace stridecam {
namespace {

enum class Boundary : std::uint8_t { kGap, kCrossing, kJump };

// A stretch of frames in which the chains cannot have exchanged.
struct Stretch {
  std::size_t first = 0;
  std::size_t last = 0;  // inclusive; the frames between are all the stretch's
  float votes = 0;
  Boundary before = Boundary::kGap;
};

float thigh_gap(const LegLabelFrame& f) {
  return f.posed ? std::fabs(f.thigh_rad[0] - f.thigh_rad[1]) : 0.0F;
}

bool jumped(const LegLabelFrame& from, const LegLabelFrame& to, float limit) {
  return std::fabs(to.thigh_rad[0] - from.thigh_rad[0]) > limit ||
         std::fabs(to.thigh_rad[1] - from.thigh_rad[1]) > limit;
}

std::vector<Stretch> stretches_of(std::span<const LegLabelFrame> frames,
                                  const LegLabellingConfig& config) {
  std::vector<Stretch> out;
  bool open = false;
  Boundary next = Boundary::kGap;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const LegLabelFrame& f = frames[i];
    if (!f.tracked) {
      open = false;
      next = Boundary::kGap;
      continue;
    }
    // A crossing (or a frame without a pose) ends the stretch; what opens
    // next is behind a crossing unless a gap comes first.
    if (!f.posed || thigh_gap(f) < config.crossing_gap_rad) {
      open = false;
      continue;
    }
    if (open && jumped(frames[i - 1], f, config.jump_rad)) {
      open = false;
      next = Boundary::kJump;
    }
    if (!open) {
      out.push_back({i, i, 0.0F, next});
      open = true;
      next = Boundary::kCrossing;
    }
    out.back().last = i;
    out.back().votes += f.vote;
  }
  return out;
}

}  // namespace

Status label_near_chains(std::span<const LegLabelFrame> frames, const LegLabellingConfig& config,
                         std::span<std::uint8_t> near_chain) {
  if (near_chain.size() != frames.size()) {
    return Status::error(StatusCode::kInvalidArgument,
                         "leg labelling: %zu frames but room for %zu labels", frames.size(),
                         near_chain.size());
  }
  if (!(config.crossing_gap_rad >= 0.0F) || !(config.jump_rad > 0.0F) ||
      !(config.prior_frames >= 0.0F) || !(config.crossing_exchange_cost >= 0.0F) ||
      !(config.jump_exchange_cost >= 0.0F)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "leg labelling needs a crossing gap >= 0, a jump > 0, prior frames "
                         ">= 0 and exchange costs >= 0");
  }
  for (std::uint8_t& n : near_chain)
    n = 0;
  const std::vector<Stretch> s = stretches_of(frames, config);
  if (s.empty()) return Status::ok();

  // cost[n]: the least cost of the stretches so far with the last one's near chain n.
  const auto evidence_cost = [&](const Stretch& st, int n) {
    const float e = st.votes / (static_cast<float>(st.last - st.first + 1) + config.prior_frames);
    return n == 0 ? -e : e;
  };
  std::array<float, 2> cost = {evidence_cost(s[0], 0), evidence_cost(s[0], 1)};
  std::vector<std::array<std::uint8_t, 2>> came_from(s.size());
  for (std::size_t k = 1; k < s.size(); ++k) {
    const float change = s[k].before == Boundary::kGap        ? 0.0F
                         : s[k].before == Boundary::kCrossing ? config.crossing_exchange_cost
                                                              : config.jump_exchange_cost;
    std::array<float, 2> next{};
    for (int n = 0; n < 2; ++n) {
      const float stay = cost[n];
      const float other = cost[1 - n] + change;
      came_from[k][n] = static_cast<std::uint8_t>(stay <= other ? n : 1 - n);
      next[n] = (stay <= other ? stay : other) + evidence_cost(s[k], n);
    }
    cost = next;
  }
  std::vector<std::uint8_t> chosen(s.size());
  chosen.back() = cost[0] <= cost[1] ? 0 : 1;
  for (std::size_t k = s.size() - 1; k > 0; --k)
    chosen[k - 1] = came_from[k][chosen[k]];

  // A crossing's frames keep the label before it: the chains meet (both on
  // one leg) before the legs cross and part after, so an exchange shows
  // where the next stretch begins.
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::size_t begin = k == 0 ? 0 : s[k].first;
    const std::size_t end = k + 1 < s.size() ? s[k + 1].first : frames.size();
    for (std::size_t i = begin; i < end; ++i)
      near_chain[i] = chosen[k];
  }
  return Status::ok();
}

Status sides_to_swap(std::span<const LegLabelFrame> frames, const LegLabellingConfig& config,
                     std::span<std::uint8_t> swap) {
  STRIDECAM_RETURN_IF_ERROR(label_near_chains(frames, config, swap));
  for (std::size_t i = 0; i < frames.size(); ++i)
    swap[i] = swap[i] != frames[i].live_near_chain ? 1 : 0;
  return Status::ok();
}

}  // namespace stridecam
