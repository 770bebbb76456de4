#pragma once

// The X display that VTK needs, for the plots of `crass assess` and for crass-view.
// Debian 12's VTK 9.1 renders through X and GLX only (no OSMesa, no EGL), even
// offscreen, and aborts the process when it cannot open the display; so both check
// or make one first. No Xlib.h here: its macros (None, Status, Bool, ...) clash with
// other headers.

#include <string>

#include <sys/types.h>

namespace crass {

/// Whether a render window can be made: $DISPLAY is set, the display opens
/// (XOpenDisplay) and has the GLX extension; `reason` says why not.
bool
displayAvailable(std::string* reason = nullptr);

namespace detail {

/// Makes sure there is a display for offscreen plots: $DISPLAY when set, else a
/// private Xvfb that lives as long as this object.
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

} // namespace detail

} // namespace crass
