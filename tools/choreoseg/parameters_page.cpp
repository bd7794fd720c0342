// SPDX-License-Identifier: GPL-3.0-or-later
#include "parameters_page.h"

#include "detector_params_cli.h"
#include "segment_params_cli.h"
#include "tracker_params_cli.h"

namespace choreoseg::cli {

std::string parameters_markdown() {
    std::string out =
        "# Parameters\n\n"
        "Every tunable the command line reaches: its flag, the key it is echoed under in the JSON "
        "`parameters`, its unit, the values it accepts, its default and why. A value outside its "
        "range is a usage error (exit 2) naming the flag and the range.\n\n"
        "Generated from the parameter tables in tools/choreoseg/ by "
        "`choreoseg help-parameters --markdown > docs/parameters.md`; a test fails when this page "
        "is stale. Each default is the struct's own member initialiser, whose comment in the named "
        "header gives the longer reason and the evidence.\n\n";
    out += param_markdown(segment_param_table());
    out += "\n";
    out += param_markdown(detector_param_table());
    out += "\n";
    out += param_markdown(tracker_param_table());
    return out;
}

}  // namespace choreoseg::cli
