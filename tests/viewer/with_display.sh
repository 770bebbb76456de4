#!/bin/sh
# Runs a command with an X display. Debian 12's VTK 9.1 renders through X (GLX) even
# offscreen, so the rendering tests need one: the current DISPLAY when set, else a
# virtual one from xvfb-run (packages xvfb, xauth) when installed. Without either the
# command runs as is and the rendering tests pass with a warning.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null 2>&1; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" "$@"
fi
exec "$@"
