// A bounded single-producer single-consumer ring, lock-free, storage fixed at
// compile time (ETL's habit: a full queue is an answer, never a reallocation).
// One thread pushes, one thread pops; the producer may hand over to another
// thread only across a synchronising event (thread start or join). Both the
// device pipeline (frame buffers, sink records) and the link (encoded
// packets, app/protocol/packet_queue.hpp) use it.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>

namespace stridecam {

template <typename T, std::size_t Capacity>
class SpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity: a power of two");

 public:
  static constexpr std::size_t capacity() { return Capacity; }

  // Producer, in place: the slot the next element goes into (nullptr when
  // full), published by commit(). For elements too large to copy twice.
  T* claim() {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == Capacity) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == Capacity) return nullptr;
    }
    return &slots_[tail & (Capacity - 1)];
  }
  void commit() {
    tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }
  bool push(const T& value) {
    T* slot = claim();
    if (slot == nullptr) return false;
    *slot = value;
    commit();
    return true;
  }

  // Consumer, in place: the oldest element (nullptr when empty), valid until pop().
  const T* front() {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_) return nullptr;
    }
    return &slots_[head & (Capacity - 1)];
  }
  void pop() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  bool pop(T& out) {
    const T* oldest = front();
    if (oldest == nullptr) return false;
    out = *oldest;
    pop();
    return true;
  }

  // Exact for the calling producer or consumer, an estimate for anyone else.
  std::size_t size() const {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }
  bool empty() const { return size() == 0; }

 private:
  static constexpr std::size_t kLine = 64;
  alignas(kLine) std::atomic<std::size_t> head_{0};  // consumer's
  std::size_t tail_cache_ = 0;                       // consumer's view of tail_
  alignas(kLine) std::atomic<std::size_t> tail_{0};  // producer's
  std::size_t head_cache_ = 0;                       // producer's view of head_
  alignas(kLine) std::array<T, Capacity> slots_{};
};

}  // namespace stridecam
