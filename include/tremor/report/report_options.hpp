// How a report draws its figures.
#pragma once

#include <string>

namespace tremor {

struct InterventionReportOptions {
  bool plots = true;  ///< draw figures with gnuplot (SVG and PNG)
  std::string gnuplot = "gnuplot";
};

}  // namespace tremor
