// A one-line progress bar for the headless run: redrawn in place on a terminal, a plain line every
// 10 % into a log.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>

namespace avalon {

/// How the bar is written.
enum class ProgressStyle {
  kTerminal,    ///< one line redrawn in place with a carriage return at each new percent
  kPlainLines,  ///< a full line (ending in a newline) at every 10 %, for logs and pipes
};

/// kTerminal if the C stream (e.g. stderr) is a terminal, kPlainLines otherwise.
ProgressStyle ProgressStyleFor(std::FILE* stream);

class ProgressBar {
 public:
  /// @param total the amount of work at 100 % (e.g. simulated seconds), > 0.
  /// @param out where to draw (std::cerr for the demo).
  /// @param width characters of bar between the brackets.
  /// @param style in place on a terminal, or plain lines into a log (ProgressStyleFor(stderr)).
  ProgressBar(double total, std::ostream& out, int width = 40,
              ProgressStyle style = ProgressStyle::kTerminal);

  /// Redraws for done units of work (clamped to [0, total]) and elapsed wall time [s]; returns the
  /// line drawn. Draws only when the shown percentage changes (kTerminal) or passes a multiple of
  /// 10 % (kPlainLines), so it is cheap to call each frame.
  std::string Update(double done, double elapsed);
  /// Draws 100 % and ends the line.
  void Finish(double elapsed);

  /// The text of the bar for done units after elapsed seconds, e.g.
  /// "[########            ]  40%  12.0/30.0  ETA 18 s".
  std::string Line(double done, double elapsed) const;

 private:
  double total_;
  std::ostream& out_;
  int width_;
  ProgressStyle style_;
  int last_percent_ = -1;
  bool finished_ = false;
};

}  // namespace avalon
