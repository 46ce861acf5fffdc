#include "solver/cli/plot.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>

#include "shared/atomic_file.hpp"

namespace towtank {

bool plot_csv(const std::filesystem::path& csv, const std::filesystem::path& png, const std::string& title,
              const std::string& x_label, const std::string& y_label, const std::vector<PlotSeries>& series, int x_column, long first_row) {
  std::string gp = "set terminal pngcairo size 1000,600\nset output '" + png.string() + "'\nset datafile separator ','\n" +
                   "set key autotitle columnhead outside right\nset grid\nset title '" + title + "'\nset xlabel '" + x_label +
                   "'\nset ylabel '" + y_label + "'\nplot ";
  for (std::size_t s = 0; s < series.size(); ++s)
    gp += (s ? ", " : "") + std::string("'") + csv.string() + "' every ::" + std::to_string(first_row + 1) + " using " + std::to_string(x_column) + ":" + std::to_string(series[s].column) +
          " with lines lw 2 title '" + series[s].title + "'";
  gp += "\n";
  std::filesystem::path script = png;
  script.replace_extension(".gp");
  write_file_atomically(script, gp);
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    spdlog::warn("gnuplot is not installed (apt-get install gnuplot-nox): no {} plot; the data are in {}", png.string(), csv.string());
    return false;
  }
  const std::string cmd = "gnuplot '" + script.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    spdlog::warn("gnuplot failed on {}; the data are in {}", script.string(), csv.string());
    return false;
  }
  return true;
}

}  // namespace towtank
