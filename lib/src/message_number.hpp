#pragma once
// A number as an error message shows it: printf's %g with the given significant digits ("0.25", "1e+308",
// "nan"). For messages only; files write numbers through stride::files.
#include <cstdio>
#include <string>

namespace stride {

inline std::string message_number(double v, int significant_digits = 6) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", significant_digits, v);
  return text;
}

}  // namespace stride
