#pragma once
// What the loopback benches share: `richmap serve --sim warehouse` started on a free port of
// 127.0.0.1 (the port read from the URL it prints), a plain HTTP GET against it, and a
// process's CPU seconds and resident memory from /proc.

#include <spawn.h>
#include <sys/types.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio.hpp>

extern char** environ;

namespace richmap::bench {

struct StartedServer {
  pid_t pid = 0;
  int port = 0;
};

// nullopt (with the reason on stderr) when it cannot start or prints no URL.
// `source`: serve's flags for what to map (default the simulated warehouse).
inline std::optional<StartedServer> StartSimulatedServer(const std::string& richmap,
                                                          std::vector<std::string> source = {"--sim", "warehouse"}) {
  int out[2];
  if (pipe(out) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  std::vector<std::string> args = {richmap, "serve", "--host", "127.0.0.1", "--port", "0"};
  args.insert(args.begin() + 2, source.begin(), source.end());
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  StartedServer server;
  if (posix_spawn(&server.pid, richmap.c_str(), &actions, nullptr, cargs.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s\n", richmap.c_str());
    return std::nullopt;
  }
  close(out[1]);
  std::string printed;
  std::smatch match;
  char c;
  while (read(out[0], &c, 1) == 1) {
    printed += c;
    if (c == '\n' && std::regex_search(printed, match, std::regex(R"(127\.0\.0\.1:(\d+)/)"))) {
      server.port = std::stoi(match[1].str());
      return server;
    }
  }
  std::fprintf(stderr, "the server printed no URL:\n%s", printed.c_str());
  return std::nullopt;
}

// The body of GET target ("" when there is none).
inline std::string HttpGet(int port, const std::string& target) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket s(io);
  s.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  const std::string request = "GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";
  boost::asio::write(s, boost::asio::buffer(request));
  std::string response;
  boost::system::error_code ec;
  char buffer[65536];
  while (true) {
    const std::size_t n = s.read_some(boost::asio::buffer(buffer), ec);
    if (ec) break;
    response.append(buffer, n);
  }
  const std::size_t body = response.find("\r\n\r\n");
  return body == std::string::npos ? "" : response.substr(body + 4);
}

// CPU seconds (user + system) and resident MB of a process.
inline std::pair<double, double> ProcessUsage(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));
  std::vector<std::string> f((std::istream_iterator<std::string>(fields)), std::istream_iterator<std::string>());
  const double cpu = (std::stod(f[11]) + std::stod(f[12])) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  double rss_mb = 0;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return {cpu, rss_mb};
}

}  // namespace richmap::bench
