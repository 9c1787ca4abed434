#include "drivers/gpio/button_debouncer.hpp"

#include <algorithm>

namespace stridecam {

ButtonDebouncer::ButtonDebouncer(const DebounceSettings& settings, bool initially_pressed)
    : settings_(settings),
      raw_pressed_(initially_pressed),
      stable_pressed_(initially_pressed),
      // A button already held at start-up is not a press: wait for its release.
      long_reported_(initially_pressed) {}

void ButtonDebouncer::on_edge(const ButtonEdge& edge) {
  const std::int64_t time_ns = std::max(edge.time_ns, raw_change_ns_);
  settle_until(time_ns);  // a level that held until this edge counts first
  ++edges_seen_;
  raw_pressed_ = edge.pressed;
  raw_change_ns_ = time_ns;
}

void ButtonDebouncer::advance_to(std::int64_t now_ns) {
  settle_until(now_ns);
}

void ButtonDebouncer::settle_until(std::int64_t now_ns) {
  if (raw_pressed_ != stable_pressed_ && now_ns - raw_change_ns_ >= settings_.debounce_ns) {
    const std::int64_t settled_ns = raw_change_ns_ + settings_.debounce_ns;
    // A long press that came due before the release settled is reported first.
    if (stable_pressed_ && !long_reported_ &&
        settled_ns - stable_press_ns_ >= settings_.long_press_ns) {
      long_reported_ = true;
      emit(ButtonGesture::kLongPress);
    }
    set_stable(raw_pressed_, raw_change_ns_);
  }
  if (stable_pressed_ && !long_reported_ && now_ns - stable_press_ns_ >= settings_.long_press_ns) {
    long_reported_ = true;
    emit(ButtonGesture::kLongPress);
  }
}

void ButtonDebouncer::set_stable(bool pressed, std::int64_t time_ns) {
  stable_pressed_ = pressed;
  if (pressed) {
    stable_press_ns_ = time_ns;
    long_reported_ = false;
    return;
  }
  if (!long_reported_) emit(ButtonGesture::kShortPress);
  long_reported_ = false;
}

void ButtonDebouncer::emit(ButtonGesture gesture) {
  if (queue_size_ == queue_.size()) {
    ++gestures_dropped_;  // the reader fell behind by more than a hand can press
    return;
  }
  queue_[(queue_head_ + queue_size_) % queue_.size()] = gesture;
  ++queue_size_;
}

bool ButtonDebouncer::pop(ButtonGesture& gesture) {
  if (queue_size_ == 0) return false;
  gesture = queue_[queue_head_];
  queue_head_ = (queue_head_ + 1) % queue_.size();
  --queue_size_;
  return true;
}

std::int64_t ButtonDebouncer::next_deadline_ns() const {
  if (raw_pressed_ != stable_pressed_) return raw_change_ns_ + settings_.debounce_ns;
  if (stable_pressed_ && !long_reported_) return stable_press_ns_ + settings_.long_press_ns;
  return kNever;
}

}  // namespace stridecam
