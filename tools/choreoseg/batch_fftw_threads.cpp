// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/batch_fftw_threads.h"

#include <dlfcn.h>

#include <mutex>

namespace choreoseg::cli::batch {

bool make_fftw_planner_thread_safe() {
    static std::once_flag once;
    static bool ok = false;
    std::call_once(once, [] {
        // RTLD_GLOBAL so the library binds to the libfftw3f already loaded (one planner).
        void* lib = ::dlopen("libfftw3f_threads.so.3", RTLD_NOW | RTLD_GLOBAL);
        if (!lib) return;
        using Fn = void (*)();
        auto fn = reinterpret_cast<Fn>(::dlsym(lib, "fftwf_make_planner_thread_safe"));
        if (!fn) return;
        fn();
        ok = true;
    });
    return ok;
}

}  // namespace choreoseg::cli::batch
