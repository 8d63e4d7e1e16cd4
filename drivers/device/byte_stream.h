#pragma once
// ByteStream: a device's byte pipe — a TCP connection or a serial line (a USB CDC-ACM port,
// or a pseudo-terminal for the emulator) — with a timeout on every read and write, and an
// Interrupt() another thread may call to make a blocked read return at once (how a source
// is stopped without waiting out a timeout).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "mapping/common/status.h"

namespace richmap::device {

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Up to `capacity` bytes; 0 when `timeout_seconds` passed with none. An error when the
  // peer closed, the line failed, or Interrupt() was called.
  virtual StatusOr<std::size_t> Read(char* buffer, std::size_t capacity, double timeout_seconds) = 0;
  // All of `bytes`, or an error (including a timeout: a device that takes no commands).
  virtual Status Write(std::string_view bytes, double timeout_seconds) = 0;
  // Thread-safe; every later Read/Write fails.
  virtual void Interrupt() = 0;
  // "tcp 10.0.0.10:10940" or "serial /dev/ttyACM0", for errors and the status.
  virtual const std::string& description() const = 0;
};

// Connects within `timeout_seconds`; the error names the address.
StatusOr<std::unique_ptr<ByteStream>> ConnectTcp(const std::string& host, int port, double timeout_seconds);
// Opens a tty raw (8N1, no echo, no flow control). The baud rate matters only for a real
// UART; a USB CDC-ACM device (the UTM-30LX) ignores it.
StatusOr<std::unique_ptr<ByteStream>> OpenSerial(const std::string& path, int baud = 115200);
// Wraps a connected descriptor (an accepted socket, a pty master); takes ownership.
std::unique_ptr<ByteStream> WrapDescriptor(int fd, std::string description);

// A listening TCP socket for emulators; Accept waits at most `timeout_seconds` (0 when none came).
class TcpListener {
 public:
  static StatusOr<std::unique_ptr<TcpListener>> Listen(const std::string& host, int port);
  ~TcpListener();
  int port() const { return port_; }
  StatusOr<std::unique_ptr<ByteStream>> Accept(double timeout_seconds);
  // True when a connection is waiting to be accepted.
  bool Pending() const;

 private:
  TcpListener(int fd, int port) : fd_(fd), port_(port) {}
  int fd_;
  int port_;
};

// A pseudo-terminal pair: the emulator holds the master, a driver opens slave_path() as a
// serial port.
class PseudoTerminal {
 public:
  static StatusOr<std::unique_ptr<PseudoTerminal>> Open();
  ~PseudoTerminal();
  const std::string& slave_path() const { return slave_path_; }
  // The master side as a stream (once; the terminal keeps the descriptor alive).
  std::unique_ptr<ByteStream> Master();

 private:
  PseudoTerminal(int master_fd, int slave_fd, std::string slave_path)
      : master_fd_(master_fd), slave_fd_(slave_fd), slave_path_(std::move(slave_path)) {}
  int master_fd_;
  int slave_fd_;
  std::string slave_path_;
};

}  // namespace richmap::device
