#include "drivers/device/byte_stream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

namespace richmap::device {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

int TimeoutMilliseconds(double seconds) {
  if (!(seconds > 0.0)) return 0;
  return static_cast<int>(std::min(seconds, 3600.0) * 1000.0 + 0.5);
}

bool SetNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

// A descriptor plus an eventfd that Interrupt() signals: every wait polls both, so a stop
// never waits out a timeout.
class FdStream : public ByteStream {
 public:
  FdStream(int fd, std::string description, bool socket)
      : fd_(fd), wake_fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)), socket_(socket), description_(std::move(description)) {
    SetNonBlocking(fd_);
  }
  ~FdStream() override {
    close(fd_);
    if (wake_fd_ >= 0) close(wake_fd_);
  }

  StatusOr<std::size_t> Read(char* buffer, std::size_t capacity, double timeout_seconds) override {
    for (;;) {
      if (interrupted_) return Status::Error(description_ + ": interrupted");
      const ssize_t n = read(fd_, buffer, capacity);
      if (n > 0) return static_cast<std::size_t>(n);
      if (n == 0) return Status::Error(description_ + ": the device closed the connection");
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) return Status::Error(description_ + ": read failed: " + ErrnoText());
      StatusOr<bool> ready = Wait(POLLIN, timeout_seconds);
      if (!ready.ok()) return ready.status();
      if (!*ready) return std::size_t{0};
      timeout_seconds = 0.0;  // one wait per call: whatever is there after it, or nothing
      const ssize_t again = read(fd_, buffer, capacity);
      if (again > 0) return static_cast<std::size_t>(again);
      if (again == 0) return Status::Error(description_ + ": the device closed the connection");
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::size_t{0};
      return Status::Error(description_ + ": read failed: " + ErrnoText());
    }
  }

  Status Write(std::string_view bytes, double timeout_seconds) override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
    while (!bytes.empty()) {
      if (interrupted_) return Status::Error(description_ + ": interrupted");
      const ssize_t n = socket_ ? send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) : write(fd_, bytes.data(), bytes.size());
      if (n > 0) {
        bytes.remove_prefix(static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Status::Error(description_ + ": write failed: " + ErrnoText());
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0.0) return Status::Error(description_ + ": write timed out after " + std::to_string(timeout_seconds) + " s");
      StatusOr<bool> ready = Wait(POLLOUT, left);
      if (!ready.ok()) return ready.status();
    }
    return Status::Ok();
  }

  void Interrupt() override {
    interrupted_ = true;
    const std::uint64_t one = 1;
    if (wake_fd_ >= 0) (void)!write(wake_fd_, &one, sizeof(one));
  }

  const std::string& description() const override { return description_; }

 private:
  // True when `events` is ready, false on timeout.
  StatusOr<bool> Wait(short events, double timeout_seconds) {
    pollfd fds[2] = {{fd_, events, 0}, {wake_fd_, POLLIN, 0}};
    for (;;) {
      const int r = poll(fds, wake_fd_ >= 0 ? 2 : 1, TimeoutMilliseconds(timeout_seconds));
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return Status::Error(description_ + ": poll failed: " + ErrnoText());
      if (interrupted_ || (fds[1].revents & POLLIN)) return Status::Error(description_ + ": interrupted");
      if (r == 0) return false;
      // POLLHUP/POLLERR: the read or write that follows reports what happened.
      return true;
    }
  }

  int fd_;
  int wake_fd_;
  bool socket_;
  std::string description_;
  std::atomic<bool> interrupted_{false};
};

}  // namespace

StatusOr<std::unique_ptr<ByteStream>> ConnectTcp(const std::string& host, int port, double timeout_seconds) {
  const std::string where = "tcp " + host + ":" + std::to_string(port);
  if (port <= 0 || port > 65535) return Status::Error(where + ": port must be 1..65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int e = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); e != 0) {
    return Status::Error(where + ": cannot resolve the host: " + gai_strerror(e));
  }
  std::string last_error = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    SetNonBlocking(fd);
    int r = connect(fd, a->ai_addr, a->ai_addrlen);
    if (r < 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      r = poll(&p, 1, TimeoutMilliseconds(timeout_seconds));
      if (r == 0) {
        last_error = "no answer within " + std::to_string(timeout_seconds) + " s";
        close(fd);
        continue;
      }
      int error = 0;
      socklen_t length = sizeof(error);
      getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
      if (error != 0) {
        last_error = std::strerror(error);
        close(fd);
        continue;
      }
      r = 0;
    }
    if (r < 0) {
      last_error = ErrnoText();
      close(fd);
      continue;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));  // commands are a few bytes each
    freeaddrinfo(found);
    return std::unique_ptr<ByteStream>(std::make_unique<FdStream>(fd, where, true));
  }
  freeaddrinfo(found);
  return Status::Error(where + ": cannot connect: " + last_error);
}

StatusOr<std::unique_ptr<ByteStream>> OpenSerial(const std::string& path, int baud) {
  const std::string where = "serial " + path;
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Status::Error(where + ": cannot open: " + ErrnoText());
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    const std::string e = ErrnoText();
    close(fd);
    return Status::Error(where + ": not a serial port: " + e);
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
  // VMIN 1: with O_NONBLOCK an empty line then reads EAGAIN; with VMIN 0 Linux returns 0,
  // which would look like the end of the stream.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  speed_t speed = B115200;
  switch (baud) {
    case 19200: speed = B19200; break;
    case 38400: speed = B38400; break;
    case 57600: speed = B57600; break;
    case 230400: speed = B230400; break;
    case 500000: speed = B500000; break;
    case 750000: speed = B500000; break;  // no termios constant; CDC-ACM ignores it anyway
    default: speed = B115200; break;
  }
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    const std::string e = ErrnoText();
    close(fd);
    return Status::Error(where + ": cannot set raw mode: " + e);
  }
  tcflush(fd, TCIOFLUSH);  // what a previous session left in the buffers is not ours
  return std::unique_ptr<ByteStream>(std::make_unique<FdStream>(fd, where, false));
}

std::unique_ptr<ByteStream> WrapDescriptor(int fd, std::string description) {
  int type = 0;
  socklen_t length = sizeof(type);
  const bool is_socket = getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &length) == 0;
  return std::make_unique<FdStream>(fd, std::move(description), is_socket);
}

StatusOr<std::unique_ptr<TcpListener>> TcpListener::Listen(const std::string& host, int port) {
  const std::string where = "listen " + host + ":" + std::to_string(port);
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Status::Error(where + ": " + ErrnoText());
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    close(fd);
    return Status::Error(where + ": not an IPv4 address");
  }
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 || listen(fd, 4) != 0) {
    const std::string e = ErrnoText();
    close(fd);
    return Status::Error(where + ": " + e);
  }
  socklen_t length = sizeof(address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  return std::unique_ptr<TcpListener>(new TcpListener(fd, ntohs(address.sin_port)));
}

TcpListener::~TcpListener() { close(fd_); }

bool TcpListener::Pending() const {
  pollfd p{fd_, POLLIN, 0};
  return poll(&p, 1, 0) > 0 && (p.revents & POLLIN);
}

StatusOr<std::unique_ptr<ByteStream>> TcpListener::Accept(double timeout_seconds) {
  pollfd p{fd_, POLLIN, 0};
  const int r = poll(&p, 1, TimeoutMilliseconds(timeout_seconds));
  if (r < 0 && errno != EINTR) return Status::Error("accept: " + ErrnoText());
  if (r <= 0) return std::unique_ptr<ByteStream>();
  sockaddr_in peer{};
  socklen_t length = sizeof(peer);
  const int fd = accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &length, SOCK_CLOEXEC);
  if (fd < 0) return std::unique_ptr<ByteStream>();  // the client went away meanwhile
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  char text[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &peer.sin_addr, text, sizeof(text));
  return std::unique_ptr<ByteStream>(
      std::make_unique<FdStream>(fd, "tcp client " + std::string(text) + ":" + std::to_string(ntohs(peer.sin_port)), true));
}

StatusOr<std::unique_ptr<PseudoTerminal>> PseudoTerminal::Open() {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0) return Status::Error("pseudo-terminal: " + ErrnoText());
  if (grantpt(master) != 0 || unlockpt(master) != 0) {
    const std::string e = ErrnoText();
    close(master);
    return Status::Error("pseudo-terminal: " + e);
  }
  char name[128];
  if (ptsname_r(master, name, sizeof(name)) != 0) {
    const std::string e = ErrnoText();
    close(master);
    return Status::Error("pseudo-terminal: " + e);
  }
  // The master side is raw too: no echo of what the driver writes, no newline translation.
  termios tio{};
  if (tcgetattr(master, &tio) == 0) {
    cfmakeraw(&tio);
    tcsetattr(master, TCSANOW, &tio);
  }
  // Held open for the terminal's life: with no slave open the master reads EIO, so a driver
  // that closes the port and opens it again (a reconnect) would end the emulator's session.
  const int slave = open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0) {
    const std::string e = ErrnoText();
    close(master);
    return Status::Error("pseudo-terminal " + std::string(name) + ": " + e);
  }
  return std::unique_ptr<PseudoTerminal>(new PseudoTerminal(master, slave, name));
}

PseudoTerminal::~PseudoTerminal() {
  close(master_fd_);
  close(slave_fd_);
}

std::unique_ptr<ByteStream> PseudoTerminal::Master() {
  return std::make_unique<FdStream>(dup(master_fd_), "pty " + slave_path_, false);
}

}  // namespace richmap::device
