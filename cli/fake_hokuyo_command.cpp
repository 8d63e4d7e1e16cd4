// richmap fake-hokuyo: a SCIP 2.0 laser of our own (drivers/hokuyo/hokuyo_emulator), serving a
// log's scans or the simulator's over TCP or a pseudo-terminal, with the faults a real line shows.

#include <csignal>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>

#include "cli/commands.h"
#include "cli/flags.h"
#include "cli/stop_signals.h"
#include "drivers/hokuyo/hokuyo_emulator.h"
#include "drivers/replay/carmen_reader.h"
#include "drivers/simulator/simulator.h"

namespace richmap::cli {

int RunFakeHokuyo(const std::vector<std::string>& args) {
  Flags flags("fake-hokuyo",
              "Serves laser scans as a Hokuyo SCIP 2.0 device (for `serve --laser scip2://...`, tests and\n"
              "demos): a CARMEN log's scans, or the simulator's, over TCP or a pseudo-terminal, paced by their\n"
              "stamps or at a fixed rate, with injected faults. Prints the address, then serves until Ctrl-C.");
  flags.String("log", "", "serve this CARMEN log's laser scans (plain or .gz)");
  flags.String("sim", "", "serve the scans of this simulated world instead (built-in name or JSON file)");
  flags.Double("duration", 120.0, "with --sim: seconds of simulation");
  flags.Int("seed", 1, "with --sim: simulator seed; faults: random seed");
  flags.Double("fov-degrees", 180.0, "field of view of the log's FLASER scans");
  flags.String("host", "127.0.0.1", "TCP address to listen on");
  flags.Int("port", 10940, "TCP port (0 = any free one)");
  flags.Bool("pty", "serve on a pseudo-terminal (the serial path) instead of TCP; prints its path");
  flags.Double("rate", 0.0, "one scan per 1/RATE s whatever the stamps say (0 = the stamps' pace)");
  flags.Double("speed", 1.0, "the stamps' pace times this");
  flags.Bool("loop", "start over after the last scan");
  flags.Double("corrupt-fraction", 0.0, "fault: this share of scans get a byte changed (their checksum fails)");
  flags.Double("garbage-fraction", 0.0, "fault: this share of scans are preceded by random bytes");
  flags.Double("stall-after", -1.0, "fault: this many seconds after the start, send nothing for --stall-seconds");
  flags.Double("stall-seconds", 5.0, "fault: how long the stall lasts");
  flags.Double("disconnect-after", -1.0, "fault: this many seconds after the start, close the connection");
  flags.String("sent-stamps", "", "at exit, write 'host_seconds log_stamp' for every scan sent (for scoring)");
  flags.Bool("exit-when-done", "exit once every scan was sent (and --linger passed)");
  flags.Double("linger", 2.0, "with --exit-when-done: seconds to keep serving after the last scan");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  if (flags.GetString("log").empty() == flags.GetString("sim").empty()) {
    std::cerr << "fake-hokuyo: give --log or --sim\n";
    return 2;
  }

  std::vector<LaserScan> scans;
  std::string what;
  if (!flags.GetString("log").empty()) {
    carmen::ReaderOptions reader;
    reader.parse.flaser_field_of_view_degrees = flags.GetDouble("fov-degrees");
    StatusOr<carmen::LogContents> log = carmen::ReadLog(flags.GetString("log"), reader);
    if (!log.ok()) {
      std::cerr << "fake-hokuyo: " << log.status().message() << "\n";
      return 1;
    }
    for (SensorMessage& m : log->messages) {
      // One device serves one laser: the front one (FLASER), as the log names it.
      if (auto* scan = std::get_if<LaserScan>(&m); scan && (scans.empty() || scan->sensor_name == scans.front().sensor_name)) {
        scans.push_back(std::move(*scan));
      }
    }
    what = "the scans of '" + flags.GetString("log") + "'";
  } else {
    StatusOr<sim::World> world = sim::LoadWorld(flags.GetString("sim"));
    StatusOr<sim::SimulatorOptions> options = LoadSimulatorOptions("");
    if (!world.ok() || !options.ok()) {
      std::cerr << "fake-hokuyo: " << (world.ok() ? options.status() : world.status()).message() << "\n";
      return 1;
    }
    what = "the scans of simulated '" + world->name + "'";
    sim::Simulator simulator(std::move(world).value(), *options, static_cast<std::uint64_t>(flags.GetInt("seed")));
    while (simulator.now_seconds() < flags.GetDouble("duration")) {
      for (SensorMessage& m : simulator.Step()) {
        if (auto* scan = std::get_if<LaserScan>(&m)) scans.push_back(std::move(*scan));
      }
    }
  }
  StatusOr<hokuyo::SensorParameters> parameters = hokuyo::ParametersForScans(scans, "UTM-30LX");
  if (!parameters.ok()) {
    std::cerr << "fake-hokuyo: " << parameters.status().message() << "\n";
    return 1;
  }
  hokuyo::EmulatorOptions options;
  options.rate_hz = flags.GetDouble("rate");
  options.speed = flags.GetDouble("speed");
  options.loop = flags.GetBool("loop");
  options.faults.corrupt_fraction = flags.GetDouble("corrupt-fraction");
  options.faults.garbage_fraction = flags.GetDouble("garbage-fraction");
  options.faults.stall_after_seconds = flags.GetDouble("stall-after");
  options.faults.stall_seconds = flags.GetDouble("stall-seconds");
  options.faults.disconnect_after_seconds = flags.GetDouble("disconnect-after");
  options.faults.seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  if (Status s = options.Validate(); !s.ok()) {
    std::cerr << "fake-hokuyo: " << s.message() << "\n";
    return 2;
  }
  if (options.rate_hz > 0.0) parameters->motor_rpm = std::max(1, static_cast<int>(std::lround(options.rate_hz * 60.0)));
  std::vector<hokuyo::Sweep> sweeps;
  sweeps.reserve(scans.size());
  for (const LaserScan& s : scans) sweeps.push_back(hokuyo::ToSweep(s, *parameters));

  const sigset_t stop_signals = BlockStopSignals();

  hokuyo::HokuyoEmulator emulator(*parameters, std::move(sweeps), options);
  Status started = flags.GetBool("pty") ? emulator.ServePty()
                                        : emulator.ServeTcp(flags.GetString("host"), static_cast<int>(flags.GetInt("port")));
  if (!started.ok()) {
    std::cerr << "fake-hokuyo: " << started.message() << "\n";
    return 1;
  }
  const std::string address = flags.GetBool("pty") ? "scip2://" + emulator.pty_path()
                                                   : "scip2://" + flags.GetString("host") + ":" + std::to_string(emulator.port());
  std::cout << "fake-hokuyo: serving " << scans.size() << " scans (" << what << ", " << parameters->last_step - parameters->first_step + 1
            << " steps of " << std::setprecision(4) << 360.0 / parameters->steps_per_turn << " deg) at " << address << std::endl;

  if (flags.GetBool("exit-when-done")) {
    // Every scan sent, then --linger more (counted in the wait's 0.1 s checks).
    double done_for = 0.0;
    WaitForStop(stop_signals, [&] {
      if (emulator.counters().finished) done_for += 0.1;
      return done_for >= flags.GetDouble("linger");
    });
  } else {
    WaitForStop(stop_signals);
  }
  emulator.Stop();
  const hokuyo::EmulatorCounters c = emulator.counters();
  std::cout << "fake-hokuyo: " << c.sweeps_sent << " scans sent over " << c.connections << " connection(s); faults: " << c.corrupted
            << " corrupted, " << c.garbage << " with garbage, " << c.stalls << " stall(s), " << c.disconnects << " disconnect(s)"
            << std::endl;
  if (!flags.GetString("sent-stamps").empty()) {
    std::ofstream out(flags.GetString("sent-stamps"));
    out << std::fixed << std::setprecision(6);
    for (const auto& [host, stamp] : emulator.SentStamps()) out << host << " " << stamp << "\n";
    if (!out) {
      std::cerr << "fake-hokuyo: cannot write " << flags.GetString("sent-stamps") << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace richmap::cli
