// SPDX-License-Identifier: GPL-3.0-or-later
// The programs' OpenMP wait policy (core/thread_policy.h): PASSIVE whatever the
// environment says. CTest runs this with OMP_WAIT_POLICY=ACTIVE in the environment.
#include "core/thread_policy.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

TELLTALE_PASSIVE_OMP_WAIT_POLICY();

namespace {

// libgomp's own report of the settings it read at start-up (OpenMP 5.1 omp_display_env).
std::string omp_settings() {
  char path[] = "/tmp/telltale-omp-env-XXXXXX";
  const int fd = mkstemp(path);
  std::fflush(stderr);
  const int saved = dup(2);
  dup2(fd, 2);
  omp_display_env(0);
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  close(fd);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  unlink(path);
  return ss.str();
}

TEST(ThreadPolicy, IdleOpenMpThreadsSleepWhateverTheEnvironmentSays) {
  const std::string s = omp_settings();
  EXPECT_NE(s.find("OMP_WAIT_POLICY = 'PASSIVE'"), std::string::npos) << s;
}

}  // namespace
