#include "render/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace avalon {

ProgressStyle ProgressStyleFor(std::FILE* stream) {
  return stream != nullptr && isatty(fileno(stream)) ? ProgressStyle::kTerminal
                                                     : ProgressStyle::kPlainLines;
}

ProgressBar::ProgressBar(double total, std::ostream& out, int width, ProgressStyle style)
    : total_(std::isfinite(total) && total > 0 ? total : 1.0),
      out_(out),
      width_(std::clamp(width, 1, 200)),
      style_(style) {}

std::string ProgressBar::Line(double done, double elapsed) const {
  if (!std::isfinite(done)) done = 0;
  done = std::clamp(done, 0.0, total_);
  const double fraction = done / total_;
  const int filled = int(std::floor(fraction * width_));
  std::string line = "[" + std::string(std::size_t(filled), '#') +
                     std::string(std::size_t(width_ - filled), ' ') + "]";
  char tail[96];
  const int percent = int(std::floor(fraction * 100.0));
  if (fraction > 0 && std::isfinite(elapsed) && elapsed > 0) {
    const double eta = elapsed * (1.0 - fraction) / fraction;
    std::snprintf(tail, sizeof(tail), " %3d%%  %.1f/%.1f  ETA %.0f s", percent, done, total_, eta);
  } else {
    std::snprintf(tail, sizeof(tail), " %3d%%  %.1f/%.1f", percent, done, total_);
  }
  return line + tail;
}

std::string ProgressBar::Update(double done, double elapsed) {
  const std::string line = Line(done, elapsed);
  const int percent =
      int(std::floor(std::clamp(std::isfinite(done) ? done : 0.0, 0.0, total_) / total_ * 100.0));
  if (finished_) return line;
  if (style_ == ProgressStyle::kTerminal) {
    if (percent != last_percent_) {
      last_percent_ = percent;
      out_ << '\r' << line << std::flush;
    }
  } else if (percent < 100 && (percent / 10 != last_percent_ / 10 || last_percent_ < 0)) {
    // One plain line per 10 % (100 % is Finish's): eleven lines in a log, no carriage returns.
    last_percent_ = percent;
    out_ << line << '\n' << std::flush;
  }
  return line;
}

void ProgressBar::Finish(double elapsed) {
  if (finished_) return;
  if (style_ == ProgressStyle::kTerminal) out_ << '\r';
  out_ << Line(total_, elapsed) << '\n' << std::flush;
  finished_ = true;
}

}  // namespace avalon
