// Kept apart from the VTK code: Xlib.h defines macros (None, Status, Bool, ...) that
// clash with other headers.
#include <crass/assess/x_display.h>

#include <X11/Xlib.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace crass {

bool
displayAvailable(std::string* reason)
{
  const auto why = [&](const std::string& text) {
    if (reason)
      *reason = text;
    return false;
  };
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
    return why("no X display (DISPLAY is not set); VTK 9.1 of Debian 12 renders "
               "through X even "
               "offscreen: run under `xvfb-run -a`");
  Display* display = XOpenDisplay(nullptr);
  if (!display)
    return why(std::string("cannot open the X display '") + name + "'; run under `xvfb-run -a`");
  int opcode = 0, event = 0, error = 0;
  const bool glx = XQueryExtension(display, "GLX", &opcode, &event, &error);
  XCloseDisplay(display);
  if (!glx)
    return why(std::string("the X display '") + name + "' has no GLX extension (OpenGL)");
  if (reason)
    reason->clear();
  return true;
}

namespace detail {

XDisplay::XDisplay()
{
  if (const char* d = std::getenv("DISPLAY"); d && *d) {
    name_ = d;
    return;
  }
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("cannot start Xvfb: pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot start Xvfb: fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    const std::string fd = std::to_string(fds[1]);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1200x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  server_ = pid;
  // Xvfb writes the display number it chose once it accepts connections.
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  while (number.find('\n') == std::string::npos && ::poll(&p, 1, 15000) > 0) {
    char buffer[32];
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0)
      break;
    number.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == '\r'))
    number.pop_back();
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) {
    ::kill(server_, SIGTERM);
    ::waitpid(server_, nullptr, 0);
    server_ = -1;
    throw std::runtime_error("plots need an X display (VTK renders through X): DISPLAY is unset and Xvfb "
                             "could not be started; install it (apt-get install xvfb) or run under xvfb-run -a");
  }
  name_ = ":" + number;
  ::setenv("DISPLAY", name_.c_str(), 1);
}

XDisplay::~XDisplay()
{
  if (server_ > 0) {
    ::unsetenv("DISPLAY");
    ::kill(server_, SIGTERM);
    ::waitpid(server_, nullptr, 0);
  }
}

} // namespace detail

} // namespace crass
