// SPDX-License-Identifier: AGPL-3.0-or-later
// Rendering needs an X display. Without one (DISPLAY unset), `bzg render` runs itself again
// under xvfb-run (Debian packages xvfb and xauth), which starts a virtual X server for the
// length of the command.
#pragma once

#include <string>

#include "render/render_options.h"

namespace bzg::render {

// Returns "" when DISPLAY is set. Otherwise replaces the process by
// `xvfb-run -a -n N -s "-screen 0 WxHx24" <this program> argv[1..]` (N from the process id)
// and does not return, or returns
// the one-line reason it could not (no xvfb-run or no xauth on PATH, naming the package; or
// already under xvfb-run and still no display).
std::string ensure_display(int argc, char** argv, const ImageSize& size);

}  // namespace bzg::render
