#include "apps/isolated_call.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>

namespace quadra::apps {
namespace {

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Child side: run the job, send its bytes through fd, exit (status 1 if the job threw: the
/// parent then reports a death, as for a crash).
[[noreturn]] void run_child(const std::function<std::string()>& job, int fd) {
  bool ok = false;
  try {
    const std::string bytes = job();
    ok = write_all(fd, bytes.data(), bytes.size());
  } catch (...) {
  }
  ::_exit(ok ? 0 : 1);
}

/// Parent side: reads fd until the child closes it or the deadline passes; true if it closed.
bool read_until(int fd, std::chrono::steady_clock::time_point deadline, std::string& data) {
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // the child closed the pipe: done (or died)
    data.append(buffer, static_cast<std::size_t>(n));
  }
}

/// A response as bytes: status, content-type length, then the content type and the body.
std::string serialize(const StudioResponse& r) {
  const std::int32_t header[2] = {r.status, static_cast<std::int32_t>(r.content_type.size())};
  std::string out(reinterpret_cast<const char*>(header), sizeof header);
  return out + r.content_type + r.body;
}

}  // namespace

ChildOutcome run_in_child(const std::function<std::string()>& job, double max_seconds) {
  ChildOutcome out;
  int fds[2];
  if (::pipe(fds) != 0) {
    out.how = "could not start: no pipe (" + std::string(std::strerror(errno)) + ")";
    return out;
  }
  const pid_t child = ::fork();
  if (child < 0) {
    out.how = "could not start: fork failed (" + std::string(std::strerror(errno)) + ")";
    ::close(fds[0]);
    ::close(fds[1]);
    return out;
  }
  if (child == 0) {
    ::close(fds[0]);
    run_child(job, fds[1]);
  }
  ::close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(max_seconds));
  const bool closed = read_until(fds[0], deadline, out.payload);
  ::close(fds[0]);
  if (!closed) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!closed) {
    out.kind = ChildOutcome::Kind::timed_out;
    out.payload.clear();
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    out.kind = ChildOutcome::Kind::finished;
  } else {
    out.payload.clear();
    out.how = WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                  : "exited with status " + std::to_string(WEXITSTATUS(status));
  }
  return out;
}

StudioResponse call_isolated(const std::function<StudioResponse()>& job, double max_seconds) {
  if (max_seconds <= 0.0) return job();
  const ChildOutcome c = run_in_child(
      [&] {
        try {
          return serialize(job());
        } catch (...) {
          return serialize(error_response(500, "internal error"));
        }
      },
      max_seconds);
  if (c.kind == ChildOutcome::Kind::timed_out)
    return error_response(503, "the computation took longer than this server's limit of " +
                                   std::to_string(max_seconds) +
                                   " s (quadra serve --max-seconds); try a larger element size");
  std::int32_t header[2];
  if (c.kind == ChildOutcome::Kind::died || c.payload.size() < sizeof header) {
    if (c.how.starts_with("could not start")) return error_response(503, "server busy: " + c.how);
    const std::string how = c.how.empty() ? "failed" : c.how;
    return error_response(500, "internal error: the computation " + how +
                                   " (the server is fine; please report this input)");
  }
  std::memcpy(header, c.payload.data(), sizeof header);
  const std::size_t type_size = static_cast<std::size_t>(header[1]);
  StudioResponse r;
  r.status = header[0];
  r.content_type = c.payload.substr(sizeof header, type_size);
  r.body = c.payload.substr(sizeof header + type_size);
  return r;
}

}  // namespace quadra::apps
