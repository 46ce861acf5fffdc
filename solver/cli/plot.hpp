#pragma once
// PNG plots of CSV columns with gnuplot (Debian's gnuplot-nox), for a quick look at a run.
#include <filesystem>
#include <string>
#include <vector>

namespace towtank {

struct PlotSeries {
  int column;  // 1-based CSV column for y
  std::string title;
};

// Writes PNG (and the .gp script beside it, to re-run or edit). Returns false, with a warning
// that says what to install, when gnuplot is not on the PATH; the CSV is the result either way.
// x is column `x_column` (1-based); data rows before `first_row` (0-based) are left out.
bool plot_csv(const std::filesystem::path& csv, const std::filesystem::path& png, const std::string& title,
              const std::string& x_label, const std::string& y_label, const std::vector<PlotSeries>& series, int x_column = 1,
              long first_row = 0);

}  // namespace towtank
