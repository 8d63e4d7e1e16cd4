// Crash and restart: `richmap serve --sim warehouse --state DIR` killed with SIGKILL at random
// moments of one run and started again on the same folder each time. Per kill it measures
// how long the restart takes until the server answers with the resumed map, and how old that
// map is: the simulated clock at the kill (read from /api/v1/status just before) less the
// resumed map's stamp. It judges, per restart:
//   - back within 10 s, with the map resumed (not a new one) and no saved file refused;
//   - the resumed map at most 5 s older than the kill;
//   - the run goes on: the simulation's clock and the map's version never go back.
// Usage: crash_restart RICHMAP_BINARY [--kills 20] [--min-seconds 2] [--max-seconds 12] [--seed 1]
// Prints a line per kill, the worst figures, and "N passed, N failed" over the restarts.
// ctest runs it with 3 kills; docs/benchmarks.md records a run with 20.

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/loopback_server.h"

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

nlohmann::json Status(int port) {
  try {
    return nlohmann::json::parse(richmap::bench::HttpGet(port, "/api/v1/status"), nullptr, false);
  } catch (const std::exception&) {
    return nlohmann::json();  // not answering yet
  }
}

// Polls the status until `ready` holds or `deadline_seconds` pass; the status then, or null.
template <typename Ready>
nlohmann::json WaitForStatus(int port, double deadline_seconds, Ready ready) {
  const Clock::time_point start = Clock::now();
  while (SecondsSince(start) < deadline_seconds) {
    nlohmann::json s = Status(port);
    if (s.is_object() && ready(s)) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return nlohmann::json();
}

double Number(const nlohmann::json& j, const nlohmann::json::json_pointer& at) {
  return j.contains(at) && j[at].is_number() ? j[at].get<double>() : -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: crash_restart RICHMAP_BINARY [--kills 20] [--min-seconds 2] [--max-seconds 12] [--seed 1]\n";
    return 2;
  }
  int kills = 20;
  double min_seconds = 2.0, max_seconds = 12.0;
  unsigned seed = 1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--kills") kills = std::atoi(value.c_str());
    else if (flag == "--min-seconds") min_seconds = std::atof(value.c_str());
    else if (flag == "--max-seconds") max_seconds = std::atof(value.c_str());
    else if (flag == "--seed") seed = static_cast<unsigned>(std::atoi(value.c_str()));
    else {
      std::cerr << "crash_restart: unknown flag " << flag << "\n";
      return 2;
    }
  }
  if (kills < 1 || !(min_seconds > 0 && max_seconds >= min_seconds)) {
    std::cerr << "crash_restart: --kills >= 1 and 0 < --min-seconds <= --max-seconds\n";
    return 2;
  }
  char folder_template[] = "/tmp/richmap-crash-XXXXXX";
  if (mkdtemp(folder_template) == nullptr) {
    std::perror("crash_restart: mkdtemp");
    return 1;
  }
  const std::string state_dir = std::string(folder_template) + "/state";
  const std::vector<std::string> source = {"--sim", "warehouse", "--state", state_dir, "--state-interval", "2"};

  std::optional<richmap::bench::StartedServer> server = richmap::bench::StartSimulatedServer(argv[1], source);
  if (!server) return 1;
  // The first kill comes once something was saved: before it there is nothing to resume.
  if (WaitForStatus(server->port, 60.0, [](const nlohmann::json& s) { return Number(s, "/state/saves"_json_pointer) >= 1; })
          .is_null()) {
    std::cerr << "crash_restart: the server saved nothing within 60 s\n";
    kill(server->pid, SIGKILL);
    return 1;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(min_seconds, max_seconds);
  std::printf("crash_restart: %d kills of `serve --sim warehouse --state`, each %.0f-%.0f s after the last start\n", kills,
              min_seconds, max_seconds);
  std::printf("kill  ran_s  sim_t_at_kill  resumed_stamp  map_age_s  restart_s  nodes  objects  version  verdict\n");
  int passed = 0, failed = 0;
  double worst_age = 0, worst_restart = 0, last_version = 0, last_sim_time = 0;
  for (int k = 1; k <= kills; ++k) {
    const double ran = delay(rng);
    // A benchmark paces itself by the clock: the kill moment is the point of the wait.
    std::this_thread::sleep_for(std::chrono::duration<double>(ran));
    const nlohmann::json before = Status(server->port);
    const double sim_at_kill = Number(before, "/simulator/time_seconds"_json_pointer);
    kill(server->pid, SIGKILL);
    waitpid(server->pid, nullptr, 0);

    const Clock::time_point restart = Clock::now();
    server = richmap::bench::StartSimulatedServer(argv[1], source);
    nlohmann::json after;
    if (server) {
      after = WaitForStatus(server->port, 10.0, [](const nlohmann::json& s) { return s.contains("mapper"); });
    }
    const double restart_seconds = SecondsSince(restart);
    const nlohmann::json resumed = after.is_object() ? after["state"]["resumed"] : nlohmann::json();
    const double stamp = Number(resumed, "/stamp_seconds"_json_pointer);
    const double age = sim_at_kill - stamp;
    const double version = Number(resumed, "/map_version"_json_pointer);
    const double sim_now = Number(after, "/simulator/time_seconds"_json_pointer);
    std::string why;
    if (!server || after.is_null()) why = "did not come back within 10 s";
    else if (!resumed.is_object() || resumed["path"].is_null()) why = "started a new map";
    else if (!resumed["refused"].empty()) why = "refused a saved file: " + resumed["refused"].dump();
    else if (sim_at_kill < 0) why = "no simulator clock before the kill";
    else if (age > 5.0) why = "the resumed map is " + std::to_string(age) + " s older than the kill";
    else if (restart_seconds > 10.0) why = "took " + std::to_string(restart_seconds) + " s";
    else if (version < last_version) why = "the map's version went back";
    else if (sim_now + 1e-6 < stamp || sim_now + 1e-6 < last_sim_time - 5.0) why = "the simulation went back in time";
    (why.empty() ? passed : failed)++;
    worst_age = std::max(worst_age, age);
    worst_restart = std::max(worst_restart, restart_seconds);
    last_version = std::max(last_version, version);
    last_sim_time = std::max(last_sim_time, sim_at_kill);
    std::printf("%4d  %5.1f  %13.2f  %13.2f  %9.2f  %9.2f  %5.0f  %7zu  %7.0f  %s\n", k, ran, sim_at_kill, stamp, age,
                restart_seconds, Number(resumed, "/nodes"_json_pointer),
                after.is_object() && after["objects"].is_array() ? after["objects"].size() : 0, version,
                why.empty() ? "ok" : why.c_str());
    std::fflush(stdout);
    if (!server) break;
  }
  if (server) {
    const nlohmann::json last = Status(server->port);
    std::printf("at the end: %s scans mapped, %s processed, map version %s, %s saves since the last start\n",
                last.contains("mapper") ? last["mapper"]["scans"].dump().c_str() : "?",
                last.contains("mapper") ? last["mapper"]["processed"].dump().c_str() : "?",
                last.contains("mapper") ? last["mapper"]["map_version"].dump().c_str() : "?",
                last.contains("state") ? last["state"]["saves"].dump().c_str() : "?");
    kill(server->pid, SIGTERM);
    waitpid(server->pid, nullptr, 0);
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder_template, ignored);
  std::printf("worst map age %.2f s (bar 5), worst restart %.2f s (bar 10)\n", worst_age, worst_restart);
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 && passed == kills ? 0 : 1;
}
