#pragma once
// The progress line of long runs: step, time, Δt, CFL, linear iterations and time left,
// written to stderr at most once per `interval` seconds of wall time.
#include <chrono>
#include <cstdio>

#include <fmt/format.h>

namespace dfsi {

class Progress {
 public:
  explicit Progress(double end_time, double interval_seconds = 2.0)
      : end_(end_time), interval_(interval_seconds), start_(Clock::now()), last_(start_) {}

  void update(long step, double t, double dt, double cfl, int iterations, bool force = false) {
    const auto now = Clock::now();
    if (!force && seconds(last_, now) < interval_) return;
    last_ = now;
    const double elapsed = seconds(start_, now);
    const double left = t > t0_ ? elapsed * (end_ - t) / (t - t0_) : 0.0;
    fmt::print(stderr, "step {:7d}  t {:.5g}/{:.5g}  dt {:.3e}  CFL {:.3f}  iters {:3d}  left {}\n", step, t, end_, dt, cfl,
               iterations, clock_text(left));
  }
  void set_start_time(double t0) { t0_ = t0; }
  double elapsed() const { return seconds(start_, Clock::now()); }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
  static std::string clock_text(double s) {
    const long total = long(s + 0.5);
    return fmt::format("{:02d}:{:02d}:{:02d}", total / 3600, (total / 60) % 60, total % 60);
  }
  double end_, interval_, t0_ = 0;
  Clock::time_point start_, last_;
};

}  // namespace dfsi
