// suggar_like bench: the connectivity benchmark of docs/performance.md on the sphere-in-box
// assembly: first assembly and re-assembly after a small motion (a tenth of the finest cell and
// 0.1 degree), on 1 and 2 threads, peak memory per point, receptors and orphans.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "shared/error.hpp"
#include "shared/euler_angles.hpp"
#include "suggar_like/cli/commands.hpp"
#include "suggar_like/connectivity_engine.hpp"
#include "suggar_like/sphere_in_box.hpp"

namespace towtank::connectivity::cli {
namespace {

struct Timing {
  double first = 0, again = 0;
  AssemblyStats first_stats, again_stats;
  std::size_t receptors = 0, orphans = 0;
};

Timing time_engine(Assembly& a, int threads, double shift) {
  omp_set_num_threads(threads);
  a.objects.set_local("sphere", RigidTransform::identity());
  Timing t;
  const auto t0 = std::chrono::steady_clock::now();
  ConnectivityEngine engine(a);  // the search trees and body surfaces count as part of a first assembly
  engine.assemble(grid_transforms(a));
  t.first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.first_stats = engine.last_stats();
  const double deg = 0.1 * 3.14159265358979323846 / 180;
  a.objects.set_local("sphere", body_placement(Eigen::Vector3d(shift, 0.6 * shift, 0.3 * shift), {0.3 * deg, 0.5 * deg, deg},
                                               Eigen::Vector3d::Zero()));
  engine.assemble(grid_transforms(a), 1);
  t.again = engine.last_stats().total_seconds;
  t.again_stats = engine.last_stats();
  t.receptors = engine.last_stats().receptors();
  t.orphans = engine.last_stats().orphans();
  return t;
}

double finest_spacing(const Assembly& a) {
  double h = 1e300;
  for (const AssemblyGrid& g : a.grids) {
    const StructuredBlock& b = g.block;
    for (int k = 0; k + 1 < b.nk(); ++k) h = std::min(h, (b.point(0, 0, k + 1) - b.point(0, 0, k)).norm());
    for (int i = 0; i + 1 < b.ni(); ++i) h = std::min(h, (b.point(i + 1, 0, 0) - b.point(i, 0, 0)).norm());
  }
  return h;
}

}  // namespace

void add_bench_command(CLI::App& app, int& status) {
  auto points = std::make_shared<double>(1e6);
  auto header = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("bench", "time the connectivity of a sphere-in-box assembly (docs/performance.md)");
  cmd->add_option("--points", *points, "total grid points of the assembly")->check(CLI::Range(1e3, 1e9));
  cmd->add_flag("--header", *header, "print the column names first");
  cmd->callback([points, header, &status] {
    try {
      Assembly a = sphere_in_box(*points);
      std::size_t n = 0;
      for (const auto& g : a.grids) n += g.block.point_count();
      const double shift = 0.1 * finest_spacing(a);
      const Timing one = time_engine(a, 1, shift);
      const Timing two = time_engine(a, 2, shift);
      rusage u{};
      getrusage(RUSAGE_SELF, &u);
      const double bytes_per_point = double(u.ru_maxrss) * 1024.0 / double(n);
      if (*header)
        std::printf("%10s %9s %9s %9s %9s %9s %10s %9s %10s %8s %8s\n", "points", "first_s", "first_s/M", "again_s", "again_s/M",
                    "first_2t", "speedup_2t", "again_2t", "receptors", "orphans", "bytes/pt");
      const double M = double(n) / 1e6;
      std::printf("%10zu %9.3f %9.3f %9.3f %9.3f %9.3f %10.2f %9.3f %10zu %8zu %8.0f\n", n, one.first, one.first / M, one.again,
                  one.again / M, two.first, one.first / two.first, two.again, one.receptors, one.orphans, bytes_per_point);
      for (const auto& [what, st] : {std::pair{"first", one.first_stats}, std::pair{"again", one.again_stats}})
        std::fprintf(stderr, "  %s (1 thread): holes %.3f s, search %.3f s (%zu searches), decisions %.3f s (%zu passes), weights %.3f s\n",
                     what, st.hole_cutting_seconds, st.search_seconds, st.searches, st.decision_seconds, st.passes, st.weight_seconds);
      status = one.orphans == 0 ? 0 : 2;
    } catch (const InputError& e) {
      std::cerr << "suggar_like bench: " << e.what() << "\n";
      status = 1;
    }
  });
}

}  // namespace towtank::connectivity::cli
