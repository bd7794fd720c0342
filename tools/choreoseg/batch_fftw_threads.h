// SPDX-License-Identifier: GPL-3.0-or-later
// FFTW's planner is not thread-safe (only fftwf_execute is), and the audio module creates
// and destroys plans per analysis. Before items run on several threads, the batch asks FFTW
// to serialise its planner itself (fftwf_make_planner_thread_safe, FFTW >= 3.3.5), which
// covers our plans and aubio's alike.
#pragma once

namespace choreoseg::cli::batch {

// True when FFTW's planner is now thread-safe. Idempotent. Looks the function up at run
// time in libfftw3f_threads, which the build does not link; false when it is missing, and
// then the caller must not run analyses concurrently.
bool make_fftw_planner_thread_safe();

}  // namespace choreoseg::cli::batch
