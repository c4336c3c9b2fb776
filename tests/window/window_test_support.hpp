#pragma once
// What every real-window test starts with: the skip when the tools are missing, and a folder.
#include <doctest/doctest.h>

#include "cli/cli_support.hpp"
#include "window/real_window.hpp"

// Skips the test case (with the reason) when Xvfb, xdotool or ImageMagick is missing.
#define SKIP_WITHOUT_WINDOW_TOOLS()                                    \
  do {                                                                 \
    if (const auto why = ::armtracker::test::missingWindowTools()) {   \
      MESSAGE("skipped: " << *why);                                    \
      return;                                                          \
    }                                                                  \
  } while (false)
