// Kept apart from the VTK code: Xlib.h defines macros (None, Status, Bool, ...) that
// clash with other headers.
#include <crass/viewer/viewer_scene.h>

#include <X11/Xlib.h>

#include <cstdlib>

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
    return why(std::string("cannot open the X display '") + name +
               "'; run under `xvfb-run -a`");
  int opcode = 0, event = 0, error = 0;
  const bool glx = XQueryExtension(display, "GLX", &opcode, &event, &error);
  XCloseDisplay(display);
  if (!glx)
    return why(std::string("the X display '") + name +
               "' has no GLX extension (OpenGL)");
  if (reason)
    reason->clear();
  return true;
}

} // namespace crass
