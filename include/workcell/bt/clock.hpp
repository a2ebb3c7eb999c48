#pragma once

#include <limits>

namespace workcell::bt {

/// The only time the engine knows: the host injects it (simulation time in episodes). Seconds.
class Clock {
 public:
  virtual ~Clock() = default;
  /// The current time in seconds.
  virtual double now() const = 0;
};

/// A clock the host sets by hand; the default clock of a tree, starting at 0.
class ManualClock final : public Clock {
 public:
  double now() const override { return now_; }
  /// Moves the clock to t (never backwards).
  void set(double t) {
    if (t > now_) now_ = t;
  }
  /// Moves the clock forward by dt.
  void advance(double dt) { set(now_ + dt); }

 private:
  double now_ = 0;
};

/// "Never" for a wake-up request.
inline constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace workcell::bt
