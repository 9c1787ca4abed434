// Particle swarm optimisation (Kennedy & Eberhart; Clerc's constriction
// coefficients, as surveyed by Poli, Kennedy & Blackwell 2007 — the paper's
// reference [26]) with a fixed budget of particles x iterations. Memory is
// fixed at compile time; random numbers come from the caller's seeded
// generator, so a run is a pure function of (seed, inputs, cost).
#pragma once

#include <array>
#include <cstdint>

#include "algo/core/check.hpp"

namespace stridecam {

// xorshift64*: small, fast and the same on every platform.
class Xorshift64 {
 public:
  explicit Xorshift64(std::uint64_t seed = 0x9E3779B97F4A7C15ULL) { reseed(seed); }
  void reseed(std::uint64_t seed) { state_ = seed != 0 ? seed : 0x9E3779B97F4A7C15ULL; }
  std::uint64_t state() const { return state_; }  // reseed(state()) resumes the sequence
  std::uint64_t next() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1DULL;
  }
  // Uniform in [0, 1): 24 random bits, exact in float.
  float uniform() { return static_cast<float>(next() >> 40) * (1.0F / 16777216.0F); }

 private:
  std::uint64_t state_;
};

inline constexpr int kSwarmMaxDims = 8;
inline constexpr int kSwarmMaxParticles = 96;

struct SwarmProblem {
  int dims = 0;
  std::array<float, kSwarmMaxDims> lower{};
  std::array<float, kSwarmMaxDims> upper{};
  // Starting points: particle i < seed_count starts here (e.g. the predicted
  // and the previous pose); the others start uniformly inside the bounds.
  int seed_count = 0;
  std::array<std::array<float, kSwarmMaxDims>, 2> seeds{};
};

struct SwarmResult {
  std::array<float, kSwarmMaxDims> best{};
  float best_cost = 0;
};

class SwarmOptimizer {
 public:
  static constexpr float kInertia = 0.7298F;       // Clerc's chi
  static constexpr float kAcceleration = 1.4962F;  // chi * 2.05

  // `cost(const float* x)` returns a float; it is called particles x
  // (iterations + 1) times.
  template <typename CostFn>
  SwarmResult minimize(const SwarmProblem& problem, int particles, int iterations, Xorshift64& rng,
                       CostFn&& cost) {
    STRIDECAM_CHECK(problem.dims > 0 && problem.dims <= kSwarmMaxDims);
    STRIDECAM_CHECK(particles > 0 && particles <= kSwarmMaxParticles);
    const int dims = problem.dims;
    SwarmResult result;
    int best_particle = 0;
    for (int p = 0; p < particles; ++p) {
      for (int d = 0; d < dims; ++d) {
        const float range = problem.upper[d] - problem.lower[d];
        float x =
            p < problem.seed_count ? problem.seeds[p][d] : problem.lower[d] + range * rng.uniform();
        x = clamp(x, problem.lower[d], problem.upper[d]);
        position_[p][d] = x;
        personal_best_[p][d] = x;
        velocity_[p][d] = (rng.uniform() - 0.5F) * 0.25F * range;
      }
      personal_cost_[p] = cost(position_[p].data());
      if (p == 0 || personal_cost_[p] < personal_cost_[best_particle]) best_particle = p;
    }
    for (int it = 0; it < iterations; ++it) {
      const std::array<float, kSwarmMaxDims> global = personal_best_[best_particle];
      for (int p = 0; p < particles; ++p) {
        for (int d = 0; d < dims; ++d) {
          const float range = problem.upper[d] - problem.lower[d];
          const float r1 = rng.uniform();
          const float r2 = rng.uniform();
          float v = kInertia * velocity_[p][d] +
                    kAcceleration * r1 * (personal_best_[p][d] - position_[p][d]) +
                    kAcceleration * r2 * (global[d] - position_[p][d]);
          v = clamp(v, -0.5F * range, 0.5F * range);
          float x = position_[p][d] + v;
          if (x < problem.lower[d] || x > problem.upper[d]) {
            x = clamp(x, problem.lower[d], problem.upper[d]);
            v = 0;
          }
          velocity_[p][d] = v;
          position_[p][d] = x;
        }
        const float c = cost(position_[p].data());
        if (c < personal_cost_[p]) {
          personal_cost_[p] = c;
          personal_best_[p] = position_[p];
          if (c < personal_cost_[best_particle]) best_particle = p;
        }
      }
    }
    result.best = personal_best_[best_particle];
    result.best_cost = personal_cost_[best_particle];
    return result;
  }

 private:
  static float clamp(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }

  std::array<std::array<float, kSwarmMaxDims>, kSwarmMaxParticles> position_{};
  std::array<std::array<float, kSwarmMaxDims>, kSwarmMaxParticles> velocity_{};
  std::array<std::array<float, kSwarmMaxDims>, kSwarmMaxParticles> personal_best_{};
  std::array<float, kSwarmMaxParticles> personal_cost_{};
};

}  // namespace stridecam
