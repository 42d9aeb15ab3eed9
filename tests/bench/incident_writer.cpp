// One writer process of the concurrent-writers benchmark (tests/bench/pg_writers.py): logs in
// to an incident log (file or postgresql:// URI) and commits COUNT incidents of the simulated
// station (three rendered scenes, W×H, analysed once before the clock starts), printing one
// line per commit as soon as it is durable: {"committed": id, "ms": insert time}. A failed
// insert prints {"failed": "..."} on stderr and ends the writer with exit code 1, unless
// VIGIL_WRITER_RETRY_S is set: then an unreachable server is retried for that many seconds
// (the store reconnects, through a multi-host URI to whichever server takes writes).
//   vigil_incident_writer LOG USER PASSWORD COUNT [W H]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "demo_incidents.h"
#include "vigil/incidents/incident_store.h"

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7) {
    std::fprintf(stderr, "usage: %s LOG USER PASSWORD COUNT [W H]\n", argv[0]);
    return 2;
  }
  using namespace vigil::incidents;
  try {
    vigil::app::DemoIncidentOptions demo;
    demo.width = argc == 7 ? std::atoi(argv[5]) : 320;
    demo.height = argc == 7 ? std::atoi(argv[6]) : 240;
    demo.camera = std::string("writer-") + std::to_string(::getpid() % 8);
    std::vector<NewIncident> incidents;
    for (int k = 0; k < 3; ++k) incidents.push_back(vigil::app::makeDemoIncident(k, demo));
    StoreOptions options;
    options.workstation = "bench-writer";
    IncidentStore store(argv[1], options);
    const Actor actor = store.login(argv[2], argv[3]);
    const int count = std::atoi(argv[4]);
    const char* retry = std::getenv("VIGIL_WRITER_RETRY_S");
    const double retrySeconds = retry ? std::atof(retry) : 0.0;
    for (int k = 0; k < count; ++k) {
      const auto start = std::chrono::steady_clock::now();
      std::int64_t id = 0;
      for (;;) {
        try {
          id = store.insert(actor, incidents[static_cast<size_t>(k) % incidents.size()]);
          break;
        } catch (const StoreUnreachableError& e) {
          const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (waited > retrySeconds) throw;
          std::fprintf(stderr, "{\"retrying\": \"%s\"}\n", e.what());
          ::usleep(200000);
        }
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      std::printf("{\"committed\": %lld, \"ms\": %.2f}\n", static_cast<long long>(id), ms);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "{\"failed\": \"%s\"}\n", e.what());
    return 1;
  }
  return 0;
}
