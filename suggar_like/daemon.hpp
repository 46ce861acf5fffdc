#pragma once
// The connectivity daemon (`suggar_like serve`): the seed paper's SUGGAR beside the flow solver.
//
//   wait for the solver's HELLO (version, assembly digest, carrier) -> answer HELLO
//   loop: MOTION -> set the objects' placements -> assemble (-> conform the free surface)
//                -> put the DCI on the carrier -> READY
//         SHUTDOWN -> exit 0;   the solver gone (EOF) or a bad frame -> clean up, exit 1
// Every request is logged with its timing. On exit, the FIFOs and shared-memory segments go.
#include <string>

namespace towtank::connectivity {

struct ServeOptions {
  std::string assembly;
  std::string run_dir;
  double connect_timeout = 60;   // s, for the solver to open its end
  double idle_timeout = 86400;   // s, between requests
  double debug_delay = 0;        // s added to every assembly (fault tests)
};

// Returns the process exit status; SIGINT/SIGTERM end the loop cleanly.
int serve(const ServeOptions& options);

}  // namespace towtank::connectivity
