// WheelCommandScript: timed wheel commands from a CSV file, as `lagr drive`
// plays them. The header is `t_s,left_mps,right_mps`; each row's speeds hold
// from its time until the next row's; the drive ends at the last row's time.
// Times must start at >= 0 and strictly increase. Blank lines and lines
// starting with '#' are skipped. A malformed file throws ConfigError naming
// the file, line and column ("cmd.csv:4:7: left_mps: 'fast' is not a number").
#pragma once

#include <string>
#include <vector>

#include "vehicle/interface/command_msgs.h"

namespace lagr::tools {

class WheelCommandScript {
 public:
  static WheelCommandScript LoadFile(const std::string& path);
  static WheelCommandScript Parse(const std::string& text, const std::string& file);

  // The command in force at t_s (the last row at or before it; zeros before the first).
  WheelCommand CommandAt(double t_s) const;
  double end_time_s() const { return rows_.empty() ? 0.0 : rows_.back().t_s; }
  const std::vector<WheelCommand>& rows() const { return rows_; }

 private:
  std::vector<WheelCommand> rows_;
};

}  // namespace lagr::tools
