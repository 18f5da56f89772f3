// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg render MESH -o FILE.png`: a picture of a curved mesh like the paper's figures, without
// a GUI. Elements are shrunk about their barycentres and coloured by kind (physical-group
// names, render_kind.h; colours, palette.h); --slice cuts the mesh, --highlight-failures
// paints the elements a bzg-certify report names. Exit 0 with a one-line summary on stdout;
// 2 for bad usage, an unreadable mesh or report, or no display and no Xvfb.
#pragma once

#include <iosfwd>

#include "certify/io/exit_code.h"
#include "render/render_options.h"

namespace CLI {
class App;
}

namespace bzg::render {

// Registers the subcommand and its options (filled into `options`) on `app`.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// argc and argv are the whole command line: without a display it runs again under xvfb-run.
ExitCode run_render(const RenderOptions& options, int argc, char** argv, std::ostream& out,
                    std::ostream& err);

}  // namespace bzg::render
