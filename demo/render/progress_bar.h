// A one-line progress bar for the headless run, redrawn in place on a terminal stream.
#pragma once

#include <ostream>
#include <string>

namespace avalon {

class ProgressBar {
 public:
  /// @param total the amount of work at 100 % (e.g. simulated seconds), > 0.
  /// @param out where to draw (std::cerr for the demo).
  /// @param width characters of bar between the brackets.
  ProgressBar(double total, std::ostream& out, int width = 40);

  /// Redraws for done units of work (clamped to [0, total]) and elapsed wall time [s]; returns the
  /// line drawn. Draws only when the shown percentage changes, so it is cheap to call each frame.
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
  int last_percent_ = -1;
  bool finished_ = false;
};

}  // namespace avalon
