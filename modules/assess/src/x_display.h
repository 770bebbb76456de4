#pragma once

// Debian 12's VTK 9.1 renders through X even offscreen and crashes without a display,
// so plotting first makes sure there is one: $DISPLAY when set, else a private Xvfb
// that lives as long as this object.

#include <string>

#include <sys/types.h>

namespace crass::detail {

class XDisplay {
public:
  /// Uses $DISPLAY, or starts `Xvfb -displayfd` and sets $DISPLAY to it. Throws
  /// std::runtime_error saying what to install or run when neither works.
  XDisplay();
  ~XDisplay();
  XDisplay(const XDisplay&) = delete;
  XDisplay&
  operator=(const XDisplay&) = delete;

  /// The display in use, e.g. ":0".
  const std::string&
  name() const
  {
    return name_;
  }

private:
  std::string name_;
  pid_t server_ = -1;
};

} // namespace crass::detail
