// SPDX-License-Identifier: GPL-3.0-or-later
// The OpenMP wait policy of Telltale's programs. Idle OpenMP threads (between parallel
// regions, and Eigen's GEMM inside the LU) spin by default, which on a loaded machine makes
// 2 threads cost more CPU than 1; the programs choose PASSIVE (idle threads sleep) themselves,
// whatever the user's environment says. libgomp reads its settings once, in its own
// initialiser, so the setting must be in the environment before it runs: an entry of the
// executable's .preinit_array, which the dynamic loader calls before any shared library's
// initialiser, with the very environment array that libc and libgomp then read. A setting
// present there is overwritten in place; if there is none the array cannot grow yet, so the
// program is started again (execve of itself) with it added. Use the macro once, in the file
// holding main().
#pragma once
#include <unistd.h>

#include <cstring>

namespace telltale::thread_policy {

inline void set_passive_wait(int, char** argv, char** env) {
  static char setting[] = "OMP_WAIT_POLICY=PASSIVE";
  static char* grown[4096];
  constexpr size_t kKey = sizeof("OMP_WAIT_POLICY=") - 1;
  size_t n = 0;
  bool found = false;
  for (; env != nullptr && env[n] != nullptr; ++n)
    if (std::strncmp(env[n], setting, kKey) == 0) {
      env[n] = setting;
      found = true;
    }
  if (found || env == nullptr || n + 2 > sizeof grown / sizeof grown[0]) return;
  for (size_t k = 0; k < n; ++k) grown[k] = env[k];
  grown[n] = setting;
  grown[n + 1] = nullptr;
  execve("/proc/self/exe", argv, grown);  // returns only on failure: run on with the default
}

}  // namespace telltale::thread_policy

#define TELLTALE_PASSIVE_OMP_WAIT_POLICY()                                                     \
  __attribute__((section(".preinit_array"), used)) static void (*const telltale_preinit_wait)( \
      int, char**, char**) = &telltale::thread_policy::set_passive_wait
